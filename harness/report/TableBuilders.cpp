#include "harness/report/TableBuilders.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include "harness/report/ReportedScore.h"
#include "metrics/AverageRank.h"

namespace rgbdbench::harness {

namespace {

using metrics::Scores;
using ScoreField = std::function<double(const Scores&)>;

constexpr int kScoreDecimals = 3;
constexpr int kRankDecimals = 2;
constexpr size_t kListedFailuresMax = 8;

std::string FormatThreshold(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
}

std::string RowLabel(const VariantEvaluation& variant) {
    std::string label = variant.variant;
    if (variant.published) label += kPublishedMarker;
    if (SomeJobsFailed(variant)) label += kIncompleteMarker;
    return label;
}

Row VariantRow(const VariantEvaluation& variant) {
    Row row;
    row.cells.push_back(Cell{RowLabel(variant), std::nullopt, false});
    row.published = variant.published;
    row.incomplete = SomeJobsFailed(variant);
    return row;
}

// The number of `scores` as a cell: "failed" when every job failed, "n/a" when the number is
// not reported (ReportedScore).
Cell ScoreCell(const VariantEvaluation& variant, const Scores& scores, double value,
               int decimals = kScoreDecimals) {
    if (AllJobsFailed(variant)) return Cell{"failed", std::nullopt, false};
    const std::optional<double> reported = ReportedScore(variant, scores, value);
    if (!reported) return Cell{"n/a", std::nullopt, false};
    return Cell{FormatFixed(*reported, decimals), *reported, false};
}

std::string ScoreHeader(const metrics::MetricProfile& profile, TableScore score) {
    return score == TableScore::kAuc ? "AUC"
                                     : "Success@" + FormatThreshold(profile.success_rate_threshold);
}

ScoreField ScoreOf(TableScore score) {
    if (score == TableScore::kAuc) return [](const Scores& s) { return s.auc; };
    return [](const Scores& s) { return s.success_rate; };
}

std::string JoinNames(const std::vector<std::string>& names) {
    std::string text;
    for (size_t i = 0; i < names.size() && i < kListedFailuresMax; ++i) {
        text += (i ? ", " : "") + names[i];
    }
    if (names.size() > kListedFailuresMax) {
        text += ", ... (" + std::to_string(names.size() - kListedFailuresMax) + " more)";
    }
    return text;
}

// " (a, b)" when the reasons are unknown; else each distinct reason once, in the order they
// first occur, with the sequences it holds for: ": <reason> (12 sequences: a, b, ...); ...".
std::string FailureGroups(const VariantEvaluation& variant) {
    const auto& names = variant.failed_sequences;
    const auto& reasons = variant.failure_reasons;
    if (reasons.size() != names.size()) return " (" + JoinNames(names) + ")";
    std::vector<std::pair<std::string, std::vector<std::string>>> groups;
    for (size_t i = 0; i < names.size(); ++i) {
        auto group = std::find_if(groups.begin(), groups.end(),
                                  [&](const auto& g) { return g.first == reasons[i]; });
        if (group == groups.end()) group = groups.insert(groups.end(), {reasons[i], {}});
        group->second.push_back(names[i]);
    }
    std::string text;
    for (const auto& [reason, sequences] : groups) {
        text += (text.empty() ? ": " : "; ") +
                (reason.empty() ? std::string("no reason given") : reason) + " (" +
                (sequences.size() == 1 ? std::string()
                                       : std::to_string(sequences.size()) + " sequences: ") +
                JoinNames(sequences) + ")";
    }
    return text;
}

// The notes every table of a profile carries: the profile, the data, the reference ground
// truth, the markers in use, the failed jobs.
std::vector<std::string> CommonNotes(const ExperimentEvaluation& experiment,
                                     const ProfileEvaluation& profile) {
    std::vector<std::string> notes;
    std::string profile_note = "Metric profile '" + profile.profile.name + "'";
    if (!profile.profile.description.empty()) profile_note += ": " + profile.profile.description;
    notes.push_back(profile_note);
    if (!experiment.dataset_description.empty()) {
        notes.push_back("Data: " + experiment.dataset_description);
    }
    if (!experiment.ground_truth_note.empty()) {
        notes.push_back("Ground truth is a reference tracker's output, not annotation: " +
                        experiment.ground_truth_note);
    }
    notes.insert(notes.end(), experiment.notes.begin(), experiment.notes.end());
    const auto& variants = profile.variants;
    if (std::any_of(variants.begin(), variants.end(),
                    [](const VariantEvaluation& v) { return v.published; })) {
        notes.push_back(std::string(kPublishedMarker) +
                        " numbers copied from the paper, not computed here; n/a = not reported");
    }
    for (const VariantEvaluation& variant : variants) {
        if (variant.jobs_failed == 0) continue;
        const int jobs = variant.jobs_done + variant.jobs_failed;
        std::string note = variant.variant + ": " + std::to_string(variant.jobs_failed) + " of " +
                           std::to_string(jobs) + " jobs failed";
        if (!variant.failed_sequences.empty()) note += FailureGroups(variant);
        note += AllJobsFailed(variant)
                    ? "; no scores"
                    : std::string("; ") + kIncompleteMarker +
                          " scored on the remaining sequences only, not ranked nor marked best";
        notes.push_back(note);
    }
    return notes;
}

Column ScoreColumn(std::string header, Better better = Better::kHigher,
                   int decimals = kScoreDecimals) {
    return Column{std::move(header), better, true, decimals};
}

bool IsProfile(const metrics::MetricProfile& profile, const std::string& prefix) {
    return profile.name.rfind(prefix, 0) == 0;
}

}  // namespace

TableScore PrimaryScore(const metrics::MetricProfile& profile) {
    if (profile.name == "ptb" || profile.success_thresholds.empty())
        return TableScore::kSuccessRate;
    return TableScore::kAuc;
}

Table BuildOverallTable(const ExperimentEvaluation& experiment, const ProfileEvaluation& profile) {
    const metrics::MetricProfile& p = profile.profile;
    struct ScoreColumnSpec {
        Column column;
        ScoreField field;
    };
    std::vector<ScoreColumnSpec> specs;
    specs.push_back({ScoreColumn(ScoreHeader(p, TableScore::kSuccessRate)),
                     [](const Scores& s) { return s.success_rate; }});
    specs.push_back(
        {ScoreColumn("Avg. overlap"), [](const Scores& s) { return s.average_overlap; }});
    if (!p.success_thresholds.empty()) {
        specs.push_back({ScoreColumn("AUC"), [](const Scores& s) { return s.auc; }});
    }
    if (!p.precision_thresholds_px.empty()) {
        specs.push_back({ScoreColumn("P@" + FormatThreshold(p.precision_score_threshold_px) + "px"),
                         [](const Scores& s) { return s.precision; }});
    }
    if (IsProfile(p, "ptb")) {
        specs.push_back({ScoreColumn("Type I err.", Better::kLower),
                         [](const Scores& s) { return s.type1_error_rate; }});
        specs.push_back({ScoreColumn("Type II err.", Better::kLower),
                         [](const Scores& s) { return s.type2_error_rate; }});
    }
    if (metrics::ReportsLongTermScores(p)) {
        specs.push_back({ScoreColumn("LT Pr"), [](const Scores& s) { return s.lt_precision; }});
        specs.push_back({ScoreColumn("LT Re"), [](const Scores& s) { return s.lt_recall; }});
        specs.push_back({ScoreColumn("LT F"), [](const Scores& s) { return s.lt_f; }});
    }

    Table table;
    table.id = p.name + "_overall";
    table.title = "Overall results (profile " + p.name + ")";
    table.columns.push_back(Column{"Variant", Better::kNone, false, 0});
    for (const auto& spec : specs) table.columns.push_back(spec.column);
    // Speed only when something was timed (released result files carry none).
    const bool any_fps = std::any_of(profile.variants.begin(), profile.variants.end(),
                                     [](const VariantEvaluation& v) { return ReportedFps(v); });
    if (any_fps) table.columns.push_back(ScoreColumn("FPS", Better::kHigher, 1));
    table.columns.push_back(Column{"Failed jobs", Better::kNone, true, 0});

    for (const VariantEvaluation& variant : profile.variants) {
        Row row = VariantRow(variant);
        const Scores& overall = variant.evaluation.overall;
        for (const auto& spec : specs) {
            row.cells.push_back(ScoreCell(variant, overall, spec.field(overall)));
        }
        const std::optional<double> fps = ReportedFps(variant);
        if (any_fps) {
            row.cells.push_back(
                fps ? Cell{FormatFixed(*fps, 1), *fps, false}
                    : Cell{AllJobsFailed(variant) ? "failed" : "n/a", std::nullopt, false});
        }
        const int jobs = variant.jobs_done + variant.jobs_failed;
        std::string failed_text = std::to_string(variant.jobs_failed);
        if (variant.jobs_failed > 0) failed_text += " of " + std::to_string(jobs);
        row.cells.push_back(Cell{failed_text, static_cast<double>(variant.jobs_failed), false});
        table.rows.push_back(std::move(row));
    }
    table.notes = CommonNotes(experiment, profile);
    std::string definition =
        ScoreHeader(p, TableScore::kSuccessRate) + ": fraction of frames with overlap " +
        (p.success_rate_strict ? "> " : ">= ") + FormatThreshold(p.success_rate_threshold);
    if (!p.success_thresholds.empty()) definition += "; AUC: mean of the success curve";
    if (!p.precision_thresholds_px.empty()) {
        definition += "; P@" + FormatThreshold(p.precision_score_threshold_px) +
                      "px: fraction of frames with centre error <= " +
                      FormatThreshold(p.precision_score_threshold_px) + " px";
    }
    table.notes.push_back(definition + ".");
    MarkBestInColumns(table);
    return table;
}

std::optional<Table> BuildCategoryRankTable(const ExperimentEvaluation& experiment,
                                            const ProfileEvaluation& profile, TableScore score) {
    const std::vector<std::string> categories = ReportedCategories(experiment, profile);
    if (categories.empty()) return std::nullopt;
    const ScoreField field = ScoreOf(score);
    const auto& variants = profile.variants;

    // ranks[v]: variant v's rank in each category (metrics::RankTrackers, competition ranking)
    // among the variants whose jobs all ran, on the scores as displayed.
    std::vector<std::vector<std::optional<int>>> ranks(variants.size());
    std::vector<std::vector<Cell>> cells(variants.size());
    for (const std::string& category : categories) {
        std::map<std::string, double> shown;  // keyed by variant index: names may repeat
        for (size_t v = 0; v < variants.size(); ++v) {
            const auto& per_category = variants[v].evaluation.per_category;
            const auto found = per_category.find(category);
            cells[v].push_back(
                found == per_category.end()
                    ? Cell{AllJobsFailed(variants[v]) ? "failed" : "n/a", std::nullopt, false}
                    : ScoreCell(variants[v], found->second, field(found->second)));
            const auto& value = cells[v].back().value;
            if (value && !SomeJobsFailed(variants[v])) {
                shown[std::to_string(v)] = DisplayedValue(*value, kScoreDecimals);
            }
        }
        const std::map<std::string, int> category_ranks = metrics::RankTrackers(shown);
        for (size_t v = 0; v < variants.size(); ++v) {
            const auto rank = category_ranks.find(std::to_string(v));
            Cell& cell = cells[v].back();
            ranks[v].push_back(rank == category_ranks.end() ? std::nullopt
                                                            : std::optional<int>(rank->second));
            if (cell.value) {
                cell.text +=
                    ranks[v].back() ? " (" + std::to_string(*ranks[v].back()) + ")" : " (-)";
            }
        }
    }

    Table table;
    table.id = profile.profile.name + "_per_category";
    table.title = ScoreHeader(profile.profile, score) + " per category (profile " +
                  profile.profile.name + ")";
    table.columns.push_back(Column{"Variant", Better::kNone, false, 0});
    table.columns.push_back(ScoreColumn("Avg. Rank", Better::kLower, kRankDecimals));
    for (const std::string& category : categories) table.columns.push_back(ScoreColumn(category));

    std::vector<std::pair<std::optional<double>, Row>> rows;
    int without_scores = 0;
    for (size_t v = 0; v < variants.size(); ++v) {
        // A variant with no category score at all (e.g. released results beside a paper's
        // attribute table) would be a row of n/a: counted in a note instead.
        if (!AllJobsFailed(variants[v]) &&
            std::none_of(cells[v].begin(), cells[v].end(), [](const Cell& c) { return c.value; })) {
            ++without_scores;
            continue;
        }
        Row row = VariantRow(variants[v]);
        // A mean over fewer categories than the others' would not be comparable.
        std::vector<int> complete_ranks;
        for (const auto& rank : ranks[v]) {
            if (rank) complete_ranks.push_back(*rank);
        }
        const std::optional<double> average =
            complete_ranks.size() == categories.size()
                ? std::optional<double>(metrics::ComputeAverageRank(complete_ranks))
                : std::nullopt;
        row.cells.push_back(average ? Cell{FormatFixed(*average, kRankDecimals), *average, false}
                            : AllJobsFailed(variants[v]) ? Cell{"failed", std::nullopt, false}
                                                         : Cell{"n/a", std::nullopt, false});
        for (Cell& cell : cells[v]) row.cells.push_back(std::move(cell));
        rows.emplace_back(average, std::move(row));
    }
    // Best average rank first (as in the paper); unranked variants last, in their given order.
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
        if (!a.first || !b.first) return a.first.has_value() && !b.first.has_value();
        return DisplayedValue(*a.first, kRankDecimals) < DisplayedValue(*b.first, kRankDecimals);
    });
    for (auto& entry : rows) table.rows.push_back(std::move(entry.second));

    table.notes = CommonNotes(experiment, profile);
    if (without_scores > 0) {
        table.notes.push_back(std::to_string(without_scores) +
                              " variant(s) without a score in any of these categories are not "
                              "listed.");
    }
    table.notes.push_back(
        "Cells: " + ScoreHeader(profile.profile, score) +
        " (rank in that category). Rank 1 = best; equal scores (as shown) share the better rank "
        "(competition ranking: 1, 2, 2, 4). Avg. Rank = mean rank over the " +
        std::to_string(categories.size()) + " categories.");
    MarkBestInColumns(table);
    return table;
}

std::optional<Table> BuildSequenceTable(const ExperimentEvaluation& experiment,
                                        const ProfileEvaluation& profile, TableScore score) {
    std::vector<const VariantEvaluation*> variants;
    std::set<std::string> sequences;
    for (const VariantEvaluation& variant : profile.variants) {
        if (variant.evaluation.per_sequence.empty() && variant.failed_sequences.empty()) continue;
        variants.push_back(&variant);
        for (const auto& [name, scores] : variant.evaluation.per_sequence) sequences.insert(name);
        sequences.insert(variant.failed_sequences.begin(), variant.failed_sequences.end());
    }
    if (sequences.empty()) return std::nullopt;
    const ScoreField field = ScoreOf(score);

    Table table;
    table.id = profile.profile.name + "_per_sequence";
    table.title = ScoreHeader(profile.profile, score) + " per sequence (profile " +
                  profile.profile.name + ")";
    table.columns.push_back(Column{"Sequence", Better::kNone, false, 0});
    for (const VariantEvaluation* variant : variants) {
        table.columns.push_back(ScoreColumn(RowLabel(*variant)));
    }
    for (const std::string& sequence : sequences) {
        Row row;
        row.cells.push_back(Cell{sequence, std::nullopt, false});
        for (const VariantEvaluation* variant : variants) {
            const auto& failed = variant->failed_sequences;
            const auto found = variant->evaluation.per_sequence.find(sequence);
            if (std::find(failed.begin(), failed.end(), sequence) != failed.end()) {
                row.cells.push_back(Cell{"failed", std::nullopt, false});
            } else if (found == variant->evaluation.per_sequence.end()) {
                row.cells.push_back(Cell{"n/a", std::nullopt, false});
            } else {
                row.cells.push_back(ScoreCell(*variant, found->second, field(found->second)));
            }
        }
        table.rows.push_back(std::move(row));
    }
    table.notes = CommonNotes(experiment, profile);
    table.notes.push_back("The best variant of each sequence is marked.");
    MarkBestInRows(table, Better::kHigher);
    return table;
}

namespace {

double Mean(const std::vector<double>& values) {
    double sum = 0;
    for (double v : values) sum += v;
    return sum / static_cast<double>(values.size());
}

// The sample standard deviation (n - 1); values has two or more entries.
double SampleSd(const std::vector<double>& values) {
    const double mean = Mean(values);
    double sum = 0;
    for (double v : values) sum += (v - mean) * (v - mean);
    return std::sqrt(sum / static_cast<double>(values.size() - 1));
}

std::string SignedFixed(double value, int decimals) {
    const std::string text = FormatFixed(value, decimals);
    return DisplayedValue(value, decimals) > 0 ? "+" + text : text;
}

Cell NotAvailable() { return Cell{"n/a", std::nullopt, false}; }

}  // namespace

std::optional<Table> BuildDatasetTable(const ExperimentEvaluation& experiment,
                                       const ProfileEvaluation& profile, TableScore score) {
    const std::vector<std::string>& datasets = experiment.datasets;
    if (datasets.size() < 2) return std::nullopt;
    const ScoreField field = ScoreOf(score);

    struct Shown {
        const VariantEvaluation* variant;
        std::vector<Cell> cells;                    // one per dataset
        std::optional<std::vector<double>> scores;  // every dataset's, when all are complete
    };
    std::vector<Shown> shown;
    int without_scores = 0;
    for (const VariantEvaluation& variant : profile.variants) {
        if (variant.per_dataset.empty() && variant.failed_per_dataset.empty()) {
            ++without_scores;
            continue;
        }
        Shown row{&variant, {}, std::vector<double>{}};
        for (const std::string& dataset : datasets) {
            const auto failed = variant.failed_per_dataset.find(dataset);
            const auto found = variant.per_dataset.find(dataset);
            if (failed != variant.failed_per_dataset.end())
                row.cells.push_back(
                    Cell{std::to_string(failed->second) + " failed", std::nullopt, false});
            else if (found == variant.per_dataset.end()) row.cells.push_back(NotAvailable());
            else row.cells.push_back(ScoreCell(variant, found->second, field(found->second)));
            if (row.cells.back().value) row.scores->push_back(*row.cells.back().value);
        }
        if (row.scores->size() != datasets.size()) row.scores.reset();
        shown.push_back(std::move(row));
    }
    if (shown.empty()) return std::nullopt;
    const auto reference = std::find_if(shown.begin(), shown.end(),
                                        [](const Shown& s) { return s.scores.has_value(); });
    const bool differences =
        reference != shown.end() &&
        std::count_if(shown.begin(), shown.end(), [](const Shown& s) { return s.scores; }) > 1;

    const std::string header = ScoreHeader(profile.profile, score);
    Table table;
    table.id = profile.profile.name + "_per_dataset";
    table.title = header + " per dataset (profile " + profile.profile.name + ")";
    table.columns.push_back(Column{"Variant", Better::kNone, false, 0});
    for (const std::string& dataset : datasets) table.columns.push_back(ScoreColumn(dataset));
    table.columns.push_back(ScoreColumn("Mean"));
    table.columns.push_back(ScoreColumn("SD", Better::kNone));
    std::string reference_name;
    if (differences) {
        reference_name = reference->variant->variant;
        table.columns.push_back(ScoreColumn("Diff. vs " + reference_name, Better::kNone));
        table.columns.push_back(ScoreColumn("SD of diff.", Better::kNone));
        table.columns.push_back(Column{"Higher on", Better::kNone, true, 0});
    }
    for (Shown& s : shown) {
        Row row = VariantRow(*s.variant);
        for (Cell& cell : s.cells) row.cells.push_back(std::move(cell));
        if (s.scores) {
            const double mean = Mean(*s.scores), sd = SampleSd(*s.scores);
            row.cells.push_back(Cell{FormatFixed(mean, kScoreDecimals), mean, false});
            row.cells.push_back(Cell{FormatFixed(sd, kScoreDecimals), sd, false});
        } else {
            row.cells.push_back(NotAvailable());
            row.cells.push_back(NotAvailable());
        }
        if (differences) {
            if (&s == &*reference) {
                for (int i = 0; i < 3; ++i)
                    row.cells.push_back(Cell{"(ref.)", std::nullopt, false});
            } else if (!s.scores) {
                for (int i = 0; i < 3; ++i) row.cells.push_back(NotAvailable());
            } else {
                std::vector<double> diff;
                int higher = 0;
                for (size_t d = 0; d < datasets.size(); ++d) {
                    diff.push_back((*s.scores)[d] - (*reference->scores)[d]);
                    if (DisplayedValue((*s.scores)[d], kScoreDecimals) >
                        DisplayedValue((*reference->scores)[d], kScoreDecimals))
                        ++higher;
                }
                const double mean = Mean(diff), sd = SampleSd(diff);
                row.cells.push_back(Cell{SignedFixed(mean, kScoreDecimals), mean, false});
                row.cells.push_back(Cell{FormatFixed(sd, kScoreDecimals), sd, false});
                row.cells.push_back(
                    Cell{std::to_string(higher) + " of " + std::to_string(datasets.size()),
                         static_cast<double>(higher), false});
            }
        }
        table.rows.push_back(std::move(row));
    }
    table.notes = CommonNotes(experiment, profile);
    if (without_scores > 0)
        table.notes.push_back(std::to_string(without_scores) +
                              " variant(s) without per-dataset scores (a paper's numbers) are not "
                              "listed.");
    std::string definition =
        "Each dataset's " + header +
        " is computed from its sequences alone, as a run over that dataset only would score "
        "it. Mean and SD (sample standard deviation, n - 1): over the " +
        std::to_string(datasets.size()) + " datasets, each weighted equally";
    if (differences)
        definition += "; Diff. vs " + reference_name + ": the variant's score minus " +
                      reference_name +
                      "'s on the same dataset, its mean and SD over the datasets; Higher on: "
                      "the datasets where the variant's score, as shown, is above " +
                      reference_name + "'s";
    table.notes.push_back(definition +
                          ". A dataset with failed jobs reads \"k failed\", and that variant's "
                          "mean, SD and differences n/a.");
    MarkBestInColumns(table);
    return table;
}

std::vector<ProfileTables> BuildReportTables(const ExperimentEvaluation& experiment) {
    std::vector<ProfileTables> all;
    for (const ProfileEvaluation& profile : experiment.profiles) {
        const TableScore score = PrimaryScore(profile.profile);
        all.push_back(ProfileTables{profile.profile.name, BuildOverallTable(experiment, profile),
                                    BuildDatasetTable(experiment, profile, score),
                                    BuildCategoryRankTable(experiment, profile, score),
                                    BuildSequenceTable(experiment, profile, score)});
    }
    return all;
}

}  // namespace rgbdbench::harness
