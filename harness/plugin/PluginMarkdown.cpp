#include "harness/plugin/PluginMarkdown.h"

#include <sstream>

#include "harness/common/Error.h"

namespace rgbdbench::harness {
namespace {

using nlohmann::json;

std::string JsonKind(const json& value) {
    if (value.is_boolean()) return "bool";
    if (value.is_number_integer()) return "integer";
    if (value.is_number()) return "number";
    if (value.is_string()) return "string";
    return value.type_name();
}

// A table cell: '|' would end the cell, a newline the row.
std::string Cell(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '|') out += "\\|";
        else if (c == '\n') out += ' ';
        else out += c;
    }
    return out;
}

std::string Code(const json& value) { return "`" + Cell(value.dump()) + "`"; }

std::string Range(const json& entry) {
    if (entry.contains("choices")) {
        std::string text;
        for (const json& choice : entry.at("choices"))
            text += (text.empty() ? "" : ", ") + Code(choice);
        return text;
    }
    const bool has_min = entry.contains("min"), has_max = entry.contains("max");
    if (has_min && has_max) return Code(entry.at("min")) + " .. " + Code(entry.at("max"));
    if (has_min) return ">= " + Code(entry.at("min"));
    if (has_max) return "<= " + Code(entry.at("max"));
    return "";
}

void WriteType(std::ostringstream& out, const std::string& plugin, const json& type) {
    out << "### `" << plugin << "/" << type.at("type").get<std::string>() << "`\n\n"
        << type.value("description", std::string()) << "\n\n";
    if (type.contains("schema") && type.at("schema").is_array()) {
        out << "| parameter | default | type | range | description |\n"
            << "| --- | --- | --- | --- | --- |\n";
        for (const json& entry : type.at("schema")) {
            const json fallback =
                type.at("defaults").value(entry.at("key").get<std::string>(), json());
            const json& value = entry.contains("default") ? entry.at("default") : fallback;
            out << "| `" << entry.at("key").get<std::string>() << "` | " << Code(value) << " | "
                << Cell(entry.value("type", JsonKind(value))) << " | " << Range(entry) << " | "
                << Cell(entry.value("description", std::string())) << " |\n";
        }
    } else {
        out << "| parameter | default | type |\n| --- | --- | --- |\n";
        for (const auto& [key, value] : type.at("defaults").items())
            out << "| `" << key << "` | " << Code(value) << " | " << JsonKind(value) << " |\n";
    }
    out << "\n";
}

}  // namespace

std::string PluginsMarkdown(const json& plugins, const std::string& plugin) {
    std::ostringstream out;
    bool found = false;
    std::string names;
    for (const json& entry : plugins) {
        const std::string name = entry.at("plugin").get<std::string>();
        names += (names.empty() ? "" : ", ") + name;
        if (!plugin.empty() && name != plugin) continue;
        found = true;
        for (const json& type : entry.at("tracker_types")) WriteType(out, name, type);
    }
    if (!plugin.empty() && !found)
        throw Error("no plugin named '" + plugin +
                    "' (found: " + (names.empty() ? std::string("none") : names) + ")");
    std::string text = out.str();
    if (!text.empty()) text.pop_back();  // one newline at the end, not two
    return text;
}

}  // namespace rgbdbench::harness
