// The rgbdbench subcommands. Each registers its options on the CLI11 app and returns the action
// that main() runs once the command line is parsed. Errors are thrown as harness::Error and
// printed by main() as one line.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace rgbdbench::cli {

// Options every command that loads plugins shares.
struct PluginOptions {
    std::vector<std::filesystem::path> folders;  // --plugin-dir, searched before the defaults
};

using Action = std::function<int()>;

// --opencv-threads accepts 1..this: more threads than any machine has cores only slows the
// trackers down, and TBB crashes at exit when asked for 100000.
constexpr int kMaxOpenCvThreads = 256;

// CLI11 checks: a finite number >= 0, and an integer >= 1 (CLI::NonNegativeNumber lets "nan"
// through; its and CLI::PositiveNumber's messages print DBL_MAX in 309 digits).
CLI::Validator FiniteNonNegativeNumber();
CLI::Validator PositiveInteger();

Action AddRunCommand(CLI::App& app, const PluginOptions& plugins);
// The hidden child mode of `run --isolate` (RunJobCommand.cpp).
Action AddRunJobCommand(CLI::App& app, const PluginOptions& plugins);
Action AddPlanCommand(CLI::App& app, const PluginOptions& plugins);
Action AddEvalCommand(CLI::App& app);
Action AddReportCommand(CLI::App& app);
Action AddPluginsCommand(CLI::App& app, const PluginOptions& plugins);
Action AddSynthCommand(CLI::App& app);
Action AddShowCommand(CLI::App& app);
Action AddTraxServerCommand(CLI::App& app, const PluginOptions& plugins);
Action AddConvertCommand(CLI::App& app);

// --plugin-dir folders, then the default search path.
std::vector<std::filesystem::path> PluginFolders(const PluginOptions& options);

}  // namespace rgbdbench::cli
