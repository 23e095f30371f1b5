// Reading a JSON file with errors that name it: one way for every JSON file the harness reads.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace rgbdbench::harness {

// Throws Error "<path>: cannot open <what>" or "<path>: not valid JSON: ..." (any error of the
// JSON library, number overflow included).
nlohmann::json ReadJsonFile(const std::filesystem::path& path, const std::string& what = "file");

}  // namespace rgbdbench::harness
