#include <iostream>
#include <nlohmann/json.hpp>

#include "harness/cli/Commands.h"
#include "harness/plugin/PluginRegistry.h"

namespace rgbdbench::cli {

Action AddPluginsCommand(CLI::App& app, const PluginOptions& plugins) {
    auto json_output = std::make_shared<bool>(false);
    app.add_flag("--json", *json_output, "Print the list as JSON");
    return [&plugins, json_output] {
        const harness::PluginRegistry registry(PluginFolders(plugins));
        if (*json_output) {
            nlohmann::json list = nlohmann::json::array();
            for (const auto& plugin : registry.Plugins()) {
                nlohmann::json types = nlohmann::json::array();
                for (const auto& type : plugin->TrackerTypes())
                    types.push_back({{"type", type.name}, {"description", type.description},
                                     {"defaults", nlohmann::json::parse(type.default_parameters)}});
                list.push_back({{"plugin", plugin->Name()}, {"version", plugin->Version()},
                                {"file", plugin->Path().string()}, {"tracker_types", types}});
            }
            std::cout << nlohmann::json{{"plugins", list}, {"load_errors", registry.LoadErrors()}}.dump(2)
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
