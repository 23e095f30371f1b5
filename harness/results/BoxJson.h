// Per-frame boxes in our JSON files: [x, y, w, h] or null (absent); checked integers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::harness {

nlohmann::json BoxesToJson(const std::vector<metrics::MaybeBox>& boxes);
// Throws Error naming `where` and the index of a malformed entry.
std::vector<metrics::MaybeBox> BoxesFromJson(const nlohmann::json& array, const std::string& where);

// An integer field in [minimum, maximum]; Error naming `where` otherwise (a float, a string or
// an out-of-range number never reaches a conversion to int).
int IntegerFromJson(const nlohmann::json& value, const std::string& where, int minimum,
                    int maximum);

}  // namespace rgbdbench::harness
