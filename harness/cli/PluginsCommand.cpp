#include <iostream>
#include <nlohmann/json.hpp>

#include "harness/cli/Commands.h"
#include "harness/plugin/PluginMarkdown.h"
#include "harness/plugin/PluginRegistry.h"

namespace rgbdbench::cli {

Action AddPluginsCommand(CLI::App& app, const PluginOptions& plugins) {
    auto json_output = std::make_shared<bool>(false);
    auto markdown = std::make_shared<std::string>();
    app.add_flag("--json", *json_output, "Print the list as JSON");
    app.add_option("--markdown", *markdown,
                   "Print the parameter tables of one plugin (or \"all\") as Markdown, as in "
                   "docs/ (scripts/update-docs.sh)")
        ->excludes("--json");
    return [&plugins, json_output, markdown] {
        const harness::PluginRegistry registry(PluginFolders(plugins));
        if (!markdown->empty()) {
            const std::string plugin = *markdown == "all" ? "" : *markdown;
            std::cout << harness::PluginsMarkdown(registry.Plugins(), plugin);
            return registry.LoadErrors().empty() ? 0 : 1;
        }
        if (*json_output) {
            nlohmann::ordered_json list = nlohmann::ordered_json::array();
            for (const auto& plugin : registry.Plugins()) {
                nlohmann::ordered_json types = nlohmann::ordered_json::array();
                for (const auto& type : plugin->TrackerTypes()) {
                    nlohmann::ordered_json entry;
                    entry["type"] = type.name;
                    entry["description"] = type.description;
                    entry["defaults"] = nlohmann::ordered_json::parse(type.default_parameters);
                    // null when the plugin publishes no schema
                    entry["parameters"] = type.has_schema
                                              ? harness::ParameterSchemaJson(type.schema)
                                              : nlohmann::ordered_json();
                    types.push_back(std::move(entry));
                }
                nlohmann::ordered_json entry;
                entry["plugin"] = plugin->Name();
                entry["version"] = plugin->Version();
                entry["file"] = plugin->Path().string();
                entry["tracker_types"] = std::move(types);
                list.push_back(std::move(entry));
            }
            nlohmann::ordered_json out;
            out["plugins"] = std::move(list);
            out["load_errors"] = registry.LoadErrors();
            std::cout << out.dump(2) << "\n";
            return registry.LoadErrors().empty() ? 0 : 1;
        }
        if (registry.Plugins().empty()) {
            std::cout << "no plugins found in:";
            for (const auto& folder : registry.Folders()) std::cout << " " << folder.string();
            std::cout << "\n";
        }
        for (const auto& plugin : registry.Plugins()) {
            std::cout << plugin->Name() << " " << plugin->Version() << "  ("
                      << plugin->Path().string() << ")\n";
            for (const auto& type : plugin->TrackerTypes()) {
                std::cout << "  " << type.name << ": " << type.description << "\n";
                if (!type.has_schema) {
                    std::cout << "    defaults: "
                              << nlohmann::ordered_json::parse(type.default_parameters).dump()
                              << "\n";
                    continue;
                }
                if (type.schema.empty()) std::cout << "    (no parameters)\n";
                for (const auto& spec : type.schema)
                    std::cout << "    " << spec.key << " = " << spec.default_value.dump() << "  ("
                              << harness::DescribeRange(spec) << ")  " << spec.description << "\n";
            }
        }
        for (const auto& error : registry.LoadErrors())
            std::cerr << "not loaded: " << error << "\n";
        return registry.LoadErrors().empty() ? 0 : 1;
    };
}

}  // namespace rgbdbench::cli
