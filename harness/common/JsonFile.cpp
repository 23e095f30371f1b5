#include "harness/common/JsonFile.h"

#include <fstream>
#include <iterator>
#include <set>
#include <vector>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

namespace {

using nlohmann::json;

// Follows the parser's events to know the JSON path of the value being read and the keys each
// open object has given so far.
class DuplicateKeyCheck {
public:
    explicit DuplicateKeyCheck(std::string where) : where_(std::move(where)) {}

    bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
        switch (event) {
            case json::parse_event_t::object_start:
            case json::parse_event_t::array_start:
                NextElement();
                open_.push_back(Level{event == json::parse_event_t::object_start, {}, {}, -1});
                break;
            case json::parse_event_t::object_end:
            case json::parse_event_t::array_end: open_.pop_back(); break;
            case json::parse_event_t::key: {
                Level& object = open_.back();
                const std::string key = parsed.get<std::string>();
                if (!object.keys.insert(key).second)
                    throw Error(where_ + ": " + Path(key) +
                                ": the key is given twice in one object (JSON readers disagree on "
                                "which one counts; keep one)");
                object.key = key;
                break;
            }
            case json::parse_event_t::value: NextElement(); break;
        }
        return true;
    }

private:
    struct Level {
        bool is_object;
        std::set<std::string> keys;  // objects: the keys given so far
        std::string key;             // objects: the key of the value being read
        long index;                  // arrays: the index of the element being read
    };

    void NextElement() {
        if (!open_.empty() && !open_.back().is_object) ++open_.back().index;
    }

    // "a.b[2].key", as JsonObjectReader writes paths.
    std::string Path(const std::string& key) const {
        std::string path;
        for (size_t i = 0; i + 1 < open_.size(); ++i) {
            const Level& level = open_[i];
            if (level.is_object) path += (path.empty() ? "" : ".") + level.key;
            else path += "[" + std::to_string(level.index) + "]";
        }
        return path + (path.empty() ? "" : ".") + key;
    }

    std::string where_;
    std::vector<Level> open_;
};

}  // namespace

json ParseJsonText(const std::string& text, const std::string& where) {
    try {
        return json::parse(text, DuplicateKeyCheck(where));
    } catch (const json::exception& e) {
        throw Error(where + ": not valid JSON: " + e.what());
    }
}

json ReadJsonFile(const std::filesystem::path& path, const std::string& what) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw Error(path.string() + ": is a folder, not a " + what);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot open " + what);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (in.bad()) throw Error(path.string() + ": cannot read " + what);
    return ParseJsonText(text, path.string());
}

}  // namespace rgbdbench::harness
