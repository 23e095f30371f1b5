// The tables of an experiment, computed once from its ExperimentEvaluation; every reporter
// renders these same Table values.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/eval/ExperimentEvaluation.h"
#include "harness/report/Table.h"

namespace rgbdbench::harness {

// The one score a category or sequence table shows.
enum class TableScore {
    kSuccessRate,  // success@0.5 (PTB paper Table 1)
    kAuc,          // area under the success curve (STC table)
};

// Success@0.5 for the "ptb" profile (the paper's PTB table) and for profiles without a success
// curve; AUC otherwise (the STC table).
TableScore PrimaryScore(const metrics::MetricProfile& profile);

// One row per variant: success@0.5, average overlap, AUC, precision@20px (when the profile has
// those curves), type I/II error rates (ptb), LT precision/recall/F (vot_lt), fps (when some
// variant was timed), failed jobs.
// A variant whose jobs all failed reads "failed" in every score cell, never 0.
Table BuildOverallTable(const ExperimentEvaluation& experiment, const ProfileEvaluation& profile);

// The paper's PTB Table 1 layout: one column per category (experiment.categories, in order),
// each cell "score (rank)", and Avg. Rank = mean rank over the categories, rows sorted by it.
// Ranks are metrics::RankTrackers' competition ranks (ties share the better rank: 1, 2, 2, 4)
// over the scores as displayed, so equal printed scores tie; Avg. Rank is
// metrics::ComputeAverageRank. Variants with failed jobs are shown but not ranked. With
// TableScore::kAuc this is the STC per-attribute AUC table. nullopt when no variant has a score in
// any category.
std::optional<Table> BuildCategoryRankTable(const ExperimentEvaluation& experiment,
                                            const ProfileEvaluation& profile, TableScore score);

// One row per sequence, one column per variant; the best variant of each sequence is marked and
// a sequence whose job failed reads "failed". nullopt when there are no per-sequence scores.
std::optional<Table> BuildSequenceTable(const ExperimentEvaluation& experiment,
                                        const ProfileEvaluation& profile, TableScore score);

// With two or more datasets (e.g. one suite rendered at several seeds): one row per variant,
// one column per dataset (experiment.datasets, in order; VariantEvaluation::per_dataset), then
// the mean and the sample standard deviation (n - 1) over the datasets, each weighted equally,
// and, beside the first variant listed that has every dataset's score (the reference), each
// other variant's paired difference from it per dataset: its mean, its standard deviation, and
// on how many datasets the variant's score is higher than the reference's (as shown).
// A dataset where some of a variant's jobs failed reads "k failed", and that variant's mean, SD
// and differences read "n/a": a mean over fewer datasets would not be comparable. Variants
// without per-dataset scores (a paper's row) are left out, with a note. nullopt with fewer than
// two datasets or no variant to show.
std::optional<Table> BuildDatasetTable(const ExperimentEvaluation& experiment,
                                       const ProfileEvaluation& profile, TableScore score);

struct ProfileTables {
    std::string profile;  // profile name
    Table overall;
    std::optional<Table> per_dataset;
    std::optional<Table> per_category;
    std::optional<Table> per_sequence;
};

// Every table of the report, for every profile, in display order.
std::vector<ProfileTables> BuildReportTables(const ExperimentEvaluation& experiment);

}  // namespace rgbdbench::harness
