// Per-frame boxes in our JSON files: [x, y, w, h] or null (absent).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::harness {

nlohmann::json BoxesToJson(const std::vector<metrics::MaybeBox>& boxes);
// Throws Error naming `where` and the index of a malformed entry.
std::vector<metrics::MaybeBox> BoxesFromJson(const nlohmann::json& array, const std::string& where);

}  // namespace rgbdbench::harness
