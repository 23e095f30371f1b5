#include <iostream>
#include <nlohmann/json.hpp>

#include "harness/cli/Commands.h"
#include "harness/plugin/PluginMarkdown.h"
#include "harness/plugin/PluginRegistry.h"

namespace rgbdbench::cli {

namespace {

// The "plugins" array of `plugins --json`, which `--markdown` renders too.
nlohmann::json PluginList(const harness::PluginRegistry& registry) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& plugin : registry.Plugins()) {
        nlohmann::json types = nlohmann::json::array();
        for (const auto& type : plugin->TrackerTypes())
            types.push_back({{"type", type.name}, {"description", type.description},
                             {"defaults", nlohmann::json::parse(type.default_parameters)}});
        list.push_back({{"plugin", plugin->Name()}, {"version", plugin->Version()},
                        {"file", plugin->Path().string()}, {"tracker_types", types}});
    }
    return list;
}

}  // namespace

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
            std::cout << harness::PluginsMarkdown(PluginList(registry), plugin) << "\n";
            return registry.LoadErrors().empty() ? 0 : 1;
        }
        if (*json_output) {
            std::cout << nlohmann::json{{"plugins", PluginList(registry)},
                                        {"load_errors", registry.LoadErrors()}}.dump(2)
                      << "\n";
            return registry.LoadErrors().empty() ? 0 : 1;
        }
        if (registry.Plugins().empty()) {
            std::cout << "no plugins found in:";
            for (const auto& folder : registry.Folders()) std::cout << " " << folder.string();
            std::cout << "\n";
        }
        for (const auto& plugin : registry.Plugins()) {
            std::cout << plugin->Name() << " " << plugin->Version() << "  (" << plugin->Path().string()
                      << ")\n";
            for (const auto& type : plugin->TrackerTypes()) {
                std::cout << "  " << type.name << ": " << type.description << "\n";
                std::cout << "    defaults: " << nlohmann::json::parse(type.default_parameters).dump()
                          << "\n";
            }
        }
        for (const auto& error : registry.LoadErrors()) std::cerr << "not loaded: " << error << "\n";
        return registry.LoadErrors().empty() ? 0 : 1;
    };
}

}  // namespace rgbdbench::cli
