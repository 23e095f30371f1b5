// The numbers of one experiment, computed once; every reporter renders this same structure.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "metrics/Evaluation.h"
#include "metrics/MetricProfile.h"

namespace rgbdbench::harness {

// Marker appended to the label of a variant whose numbers were copied from a paper (in every
// table, and in the notes that explain it).
inline constexpr const char* kPublishedMarker = "\xE2\x80\xA0";  // U+2020 dagger

// One tracker variant (a plugin's tracker type with one parameter set) over the experiment's
// sequences.
struct VariantEvaluation {
    std::string variant;       // display name, e.g. "csrt" or "otr[lambda=0.01]"
    std::string plugin;        // plugin name
    std::string tracker_type;  // tracker type within the plugin
    bool published = false;    // numbers copied from a paper, not computed here
    double fps = 0;            // frames / sum of update() times (init excluded)
    double init_time_s = 0;    // mean init() time per sequence
    int jobs_done = 0;
    int jobs_failed = 0;                        // failed jobs are listed, never scored as zeros
    std::vector<std::string> failed_sequences;  // labels of the sequences whose job failed
    // Why, one per failed_sequences entry (may be empty when unknown). Reports print each
    // distinct reason once, with the sequences it holds for.
    std::vector<std::string> failure_reasons;
    metrics::TrackerEvaluation evaluation;
    // With two or more datasets (e.g. one suite rendered at several seeds): each dataset's
    // sequences scored alone, as a run over that dataset only would score them (the profile's
    // pooling within it), keyed by dataset name; empty otherwise. A dataset where some of the
    // variant's jobs failed is scored on the rest and counted in failed_per_dataset.
    std::map<std::string, metrics::Scores> per_dataset;
    std::map<std::string, int> failed_per_dataset;  // failed jobs per dataset, when any
};

// All variants scored under one metric profile.
struct ProfileEvaluation {
    metrics::MetricProfile profile;
    std::vector<VariantEvaluation> variants;
};

struct ExperimentEvaluation {
    std::string name;                 // experiment name (from the config)
    std::string dataset_description;  // e.g. "PTB bag1 (1 sequence, 273 frames)"
    // Set when the "ground truth" is another tracker's output used as a reference (e.g. DAL on
    // bag1): every table then says so.
    std::string ground_truth_note;
    // Anything else a reader of the numbers must know (rows ignored, sequences left out, ...).
    std::vector<std::string> notes;
    std::vector<std::string> categories;  // category / attribute names in display order
    // The datasets scored, in the order the run lists them (VariantEvaluation::per_dataset).
    std::vector<std::string> datasets;
    std::vector<ProfileEvaluation> profiles;
};

}  // namespace rgbdbench::harness
