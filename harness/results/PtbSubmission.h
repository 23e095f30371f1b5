// The PTB evaluation server's submission format: one <seq>.txt per sequence, one line per frame,
// "x1,y1,x2,y2" (top-left, bottom-right) or "NaN,NaN,NaN,NaN" when the tracker reports absence.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::harness {

std::string FormatPtbSubmission(const std::vector<metrics::MaybeBox>& boxes);

// Writes <folder>/<variant id>/<seq>.txt for every successful job of a run (failed jobs are
// left out, never written as NaN; <seq> is dataset/name where two datasets share a name) and
// removes any other .txt file under folder, left from an earlier report; returns the number
// of files written.
int WritePtbSubmissions(const std::filesystem::path& run_folder,
                        const std::filesystem::path& folder);

}  // namespace rgbdbench::harness
