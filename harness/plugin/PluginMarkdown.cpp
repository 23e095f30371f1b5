#include "harness/plugin/PluginMarkdown.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "harness/common/Error.h"
#include "harness/plugin/ParameterSchema.h"

namespace rgbdbench::harness {
namespace {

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

std::string Code(const nlohmann::json& value) { return "`" + Cell(value.dump()) + "`"; }

}  // namespace

std::string TrackerTypeMarkdown(const std::string& plugin, const TrackerTypeInfo& type) {
    std::ostringstream out;
    out << "### `" << plugin << "/" << type.name << "`\n\n" << type.description << "\n\n";
    if (type.has_schema) {
        out << "| parameter | default | type and range | description |\n"
            << "| --- | --- | --- | --- |\n";
        for (const ParameterSpec& spec : type.schema)
            out << "| `" << spec.key << "` | " << Code(spec.default_value) << " | "
                << Cell(DescribeRange(spec)) << " | " << Cell(spec.description) << " |\n";
    } else {
        out << "| parameter | default | type |\n| --- | --- | --- |\n";
        const nlohmann::json defaults = nlohmann::json::parse(type.default_parameters);
        for (const auto& [key, value] : defaults.items())
            out << "| `" << key << "` | " << Code(value) << " | " << SchemaTypeOf(value) << " |\n";
    }
    return out.str();
}

std::string PluginsMarkdown(const std::vector<std::shared_ptr<const Plugin>>& plugins,
                            const std::string& plugin) {
    std::string text, names;
    bool found = false;
    for (const auto& p : plugins) {
        names += (names.empty() ? "" : ", ") + p->Name();
        if (!plugin.empty() && p->Name() != plugin) continue;
        found = true;
        for (const TrackerTypeInfo& type : p->TrackerTypes())
            text += (text.empty() ? "" : "\n") + TrackerTypeMarkdown(p->Name(), type);
    }
    if (!plugin.empty() && !found)
        throw Error("no plugin named '" + plugin + "' (found: " + (names.empty() ? "none" : names) +
                    ")");
    return text;
}

}  // namespace rgbdbench::harness
