// Reading per-frame box files: ground truth and tracker results of every benchmark we know.
// Accepts comma, tab, semicolon or space separators, CRLF line ends, a trailing separator,
// and "NaN" rows (target absent). Every malformed line is an Error naming file:line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::harness {

enum class BoxFormat {
    kXYWH,     // x, y, w, h (top-left and size): PTB/STC ground truth, STC results, OTB
    kX1Y1X2Y2  // x1, y1, x2, y2 (top-left, bottom-right): PTB submissions
};

struct BoxFileOptions {
    BoxFormat format = BoxFormat::kXYWH;
    // Columns after the fourth are allowed and ignored (PTB ground truth has x,y,w,h,k).
    bool allow_extra_columns = true;
    // A row of all zeros means "absent" (several STC/OTB result files mark failures this way).
    bool zero_box_is_absent = false;
};

std::vector<metrics::MaybeBox> ReadBoxFile(const std::filesystem::path& path,
                                           const BoxFileOptions& options = {});

// The same for text already in memory; `where` names its source in messages ("<file>:<line>").
std::vector<metrics::MaybeBox> ReadBoxText(const std::string& text, const BoxFileOptions& options,
                                           const std::string& where);

// Parses one line (exposed for tests and fuzzing); `where` prefixes error messages.
metrics::MaybeBox ParseBoxLine(const std::string& line, const BoxFileOptions& options,
                               const std::string& where);

}  // namespace rgbdbench::harness
