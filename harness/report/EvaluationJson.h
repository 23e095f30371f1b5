// The machine-readable numbers of an evaluation (`rgbdbench eval --json`, evaluation.json).
#pragma once

#include <nlohmann/json.hpp>

#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::harness {

// One profile:
//   {"profile": "<name>",
//    "trackers": {"<variant>": {"auc": .., "precision20": .., "success50": ..,
//                               "average_overlap": .., "fps": ..,
//                               "per_category": {"<category>": {"auc": .., "precision20": ..,
//                                                "success50": .., "average_overlap": ..}},
//                               "failed_jobs": <int>, "published": <bool>}, ...}}
// A published variant (numbers copied from a paper) is keyed "<variant> (published)".
// success50 is the profile's success rate (success@0.5), precision20 its precision at
// precision_score_threshold_px (20 px). A number that is not reported (every job failed,
// nothing scored, a published variant without it, fps not measured) is null, never 0.
// Throws std::invalid_argument when two variants share a name.
nlohmann::json ProfileToJson(const ProfileEvaluation& profile);

// {"schema_version": 1, "experiment": .., "dataset": .., "ground_truth_note": ..,
//  "profiles": [ProfileToJson(p) for each profile]}
nlohmann::json ExperimentToJson(const ExperimentEvaluation& experiment);

}  // namespace rgbdbench::harness
