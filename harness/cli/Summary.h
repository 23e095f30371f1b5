// What run, eval and report print: the overall table of each profile, as text or JSON.
#pragma once

#include <ostream>

#include "harness/eval/ExperimentEvaluation.h"

namespace rgbdbench::cli {

// Console tables: per profile the overall table, then per category when there are categories.
void PrintTables(const harness::ExperimentEvaluation& evaluation, std::ostream& out);

// One profile: {"profile": ..., "trackers": {...}}; several: an array of those.
void PrintJson(const harness::ExperimentEvaluation& evaluation, std::ostream& out);

}  // namespace rgbdbench::cli
