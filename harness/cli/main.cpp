// rgbdbench: run RGB-D tracker plugins on PTB/STC-layout data, evaluate and report.
#include <rgbdbench/version.h>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <string>

#include "harness/cli/Commands.h"
#include "harness/common/Error.h"
#include "harness/plugin/PluginRegistry.h"

namespace rgbdbench::cli {

std::vector<std::filesystem::path> PluginFolders(const PluginOptions& options) {
    std::vector<std::filesystem::path> folders = options.folders;
    for (auto& folder : harness::DefaultPluginFolders()) folders.push_back(folder);
    return folders;
}

namespace {

// The whole of `text` as a number, or nullopt.
std::optional<double> WholeNumber(const std::string& text) {
    try {
        size_t used = 0;
        const double value = std::stod(text, &used);
        if (used == text.size()) return value;
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

}  // namespace

// CLI11's PositiveNumber and NonNegativeNumber let "nan" through and print their bound, DBL_MAX,
// as a 309-digit number: these say what is expected in words.
CLI::Validator FiniteNonNegativeNumber() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const std::optional<double> value = WholeNumber(text);
            if (!value || !std::isfinite(*value) || *value < 0)
                return "expected a finite number >= 0, found " + text;
            return "";
        },
        "NUMBER >= 0");
}

CLI::Validator PositiveInteger() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const std::optional<double> value = WholeNumber(text);
            if (!value || !(*value >= 1 && *value <= 2147483647.0) || *value != std::floor(*value))
                return "expected an integer >= 1, found " + text;
            return "";
        },
        "INTEGER >= 1");
}

namespace {

// CLI11 quotes the offending value whole: a 300-digit number, or a pasted paragraph, would fill
// the screen. Words longer than this are shortened to their start and their length.
constexpr size_t kLongestQuotedWord = 40;

std::string ShortenLongWords(const std::string& text) {
    std::string out, word;
    auto flush = [&] {
        if (word.size() > kLongestQuotedWord)
            word = word.substr(0, 24) + "... (" + std::to_string(word.size()) + " characters)";
        out += word;
        word.clear();
    };
    for (char c : text) {
        if (c == ' ' || c == '\n') {
            flush();
            out += c;
        } else {
            word += c;
        }
    }
    flush();
    return out;
}

}  // namespace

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
    add("show",
        "Write a contact sheet PNG (or an MP4 with --video) of a sequence: RGB beside "
        "depth, ground truth and tracker boxes",
        [&](CLI::App& c) { return cli::AddShowCommand(c); });
    add("trax-server",
        "Serve a tracker plugin over TraX on stdin/stdout (for the VOT toolkit or any TraX client)",
        [&](CLI::App& c) { return cli::AddTraxServerCommand(c, plugin_options); });
    add("convert", "Write a dataset (PTB, STC, rendered, VOT) in the VOT toolkit's layout",
        [&](CLI::App& c) { return cli::AddConvertCommand(c); });
    // Command-line errors are one line, like every other error, and exit 2 as documented
    // (CLI11's own codes, 105, 106, ..., are not); --help and --version exit 0.
    app.failure_message([](const CLI::App*, const CLI::Error& e) {
        return "rgbdbench: error: " + cli::ShortenLongWords(e.what()) +
               "\nRun with --help for more information.\n";
    });
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == static_cast<int>(CLI::ExitCodes::Success) ? 0 : 2;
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
