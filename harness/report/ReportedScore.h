// Which numbers of a variant are reported, and which are failures or not available: the one
// rule every table, JSON and plot follows, so that a failure never reads as a zero.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::harness {

// Every job of the variant failed: it has no scores at all.
bool AllJobsFailed(const VariantEvaluation& variant);
// Some jobs failed and some ran: its scores cover fewer sequences than the other variants'.
bool SomeJobsFailed(const VariantEvaluation& variant);

// `value` (a field of `scores`) as reported: nullopt when every job failed, when nothing was
// scored (frame_count == 0), or, for a published variant, when the value is 0 (the paper does
// not give it: published Scores hold only the numbers copied from the paper).
std::optional<double> ReportedScore(const VariantEvaluation& variant, const metrics::Scores& scores,
                                    double value);
// The variant's fps, or nullopt when it was not measured (all jobs failed, or published
// without a speed).
std::optional<double> ReportedFps(const VariantEvaluation& variant);

// The categories the report shows for a profile: the experiment's, in its order (without a
// list, every category some variant was scored on, sorted), keeping those where some variant
// has a score.
std::vector<std::string> ReportedCategories(const ExperimentEvaluation& experiment,
                                            const ProfileEvaluation& profile);

}  // namespace rgbdbench::harness
