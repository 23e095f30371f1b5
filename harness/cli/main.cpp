// rgbdbench: run RGB-D tracker plugins on PTB/STC-layout data, evaluate and report.
#include <iostream>
#include <map>
#include <rgbdbench/version.h>

#include "harness/cli/Commands.h"
#include "harness/common/Error.h"
#include "harness/plugin/PluginRegistry.h"

namespace rgbdbench::cli {

std::vector<std::filesystem::path> PluginFolders(const PluginOptions& options) {
    std::vector<std::filesystem::path> folders = options.folders;
    for (auto& folder : harness::DefaultPluginFolders()) folders.push_back(folder);
    return folders;
}

}  // namespace rgbdbench::cli

int main(int argc, char** argv) {
    using namespace rgbdbench;
    CLI::App app{"rgbdbench: a benchmark harness for RGB-D single-object trackers"};
    app.require_subcommand(1);
    app.set_version_flag("--version", kVersion);
    cli::PluginOptions plugin_options;
    app.add_option("--plugin-dir", plugin_options.folders,
                   "Folder with tracker plugins (lib*.so); searched before build/plugins and "
                   "$RGBDBENCH_PLUGIN_PATH")
        ->check(CLI::ExistingDirectory);
    std::map<CLI::App*, cli::Action> actions;
    auto add = [&](const char* name, const char* help, auto&& adder) {
        CLI::App* command = app.add_subcommand(name, help);
        actions[command] = adder(*command);
    };
    add("run", "Run an experiment config (jobs already done are skipped)",
        [&](CLI::App& c) { return cli::AddRunCommand(c, plugin_options); });
    {
        // No description and no group: left out of --help, it is for `run --isolate` only.
        CLI::App* child = app.add_subcommand("run-job", "");
        child->group("");
        actions[child] = cli::AddRunJobCommand(*child, plugin_options);
    }
    add("plan", "Print the job list of a config (or of one --shard K/N) and what is already done",
        [&](CLI::App& c) { return cli::AddPlanCommand(c, plugin_options); });
    add("eval", "Evaluate a run folder, or a folder of tracker results against ground truth",
        [&](CLI::App& c) { return cli::AddEvalCommand(c); });
    add("report", "Write tables, plots, an HTML page and a PTB submission for a run",
        [&](CLI::App& c) { return cli::AddReportCommand(c); });
    add("plugins", "List the tracker plugins found and their default parameters",
        [&](CLI::App& c) { return cli::AddPluginsCommand(c, plugin_options); });
    add("synth", "Render a suite of RGB-D sequences with exact ground truth (PTB layout)",
        [&](CLI::App& c) { return cli::AddSynthCommand(c); });
    add("show", "Write a contact sheet PNG (or an MP4 with --video) of a sequence: RGB beside "
               "depth, ground truth and tracker boxes",
        [&](CLI::App& c) { return cli::AddShowCommand(c); });
    add("trax-server", "Serve a tracker plugin over TraX on stdin/stdout (for the VOT toolkit or any TraX client)",
        [&](CLI::App& c) { return cli::AddTraxServerCommand(c, plugin_options); });
    add("convert", "Write a dataset (PTB, STC, rendered, VOT) in the VOT toolkit's layout",
        [&](CLI::App& c) { return cli::AddConvertCommand(c); });
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        for (auto& [command, action] : actions)
            if (command->parsed()) return action();
    } catch (const harness::Error& e) {
        std::cerr << "rgbdbench: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "rgbdbench: error: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
