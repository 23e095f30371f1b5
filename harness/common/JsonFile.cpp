#include "harness/common/JsonFile.h"

#include <fstream>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

nlohmann::json ReadJsonFile(const std::filesystem::path& path, const std::string& what) {
    std::ifstream in(path);
    if (!in) throw Error(path.string() + ": cannot open " + what);
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw Error(path.string() + ": not valid JSON: " + e.what());
    }
}

}  // namespace rgbdbench::harness
