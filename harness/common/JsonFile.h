// Reading a JSON file with errors that name it: one way for every JSON file the harness reads.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace rgbdbench::harness {

// Throws Error "<path>: cannot open <what>", "<path>: is a folder, not a <what>" or
// "<path>: not valid JSON: ..." (any error of the JSON library, number overflow included), and
// refuses an object that gives one key twice (ParseJsonText).
nlohmann::json ReadJsonFile(const std::filesystem::path& path, const std::string& what = "file");

// Parses JSON text; `where` names its source in messages. An object that holds the same key twice
// is an Error naming its JSON path ("<where>: trackers[0].parameters.padding: the key is given
// twice"): JSON readers disagree on which of the two counts, so neither is taken.
nlohmann::json ParseJsonText(const std::string& text, const std::string& where);

}  // namespace rgbdbench::harness
