// rgbdbench synth: render a suite of RGB-D sequences with exact ground truth (PTB layout).
#include <iomanip>
#include <iostream>
#include <memory>

#include "harness/cli/Commands.h"
#include "harness/common/Error.h"
#include "harness/synth/Suite.h"
#include "harness/synth/SuiteWriter.h"

namespace rgbdbench::cli {

namespace {

struct SynthCommandOptions {
    std::string suite = "default";
    std::filesystem::path out;
    uint32_t seed = 1;
    int jobs = 0;
    bool force = false;
    bool exact_depth = false;
    bool list = false;
};

// The suite's sequences as a Markdown table (docs/benchmark.md is generated from it).
void PrintSuiteTable(const std::string& suite, uint32_t seed) {
    std::cout << "| sequence | frames | what it tests | categories |\n| --- | --- | --- | --- |\n";
    for (const synth::SequenceScript& script : synth::MakeSuite(suite, seed)) {
        std::string categories;
        for (const std::string& c : script.categories)
            categories += (categories.empty() ? "" : " ") + c;
        std::cout << "| `" << script.name << "` | " << script.frame_count << " | " << script.tests
                  << " | " << categories << " |\n";
    }
}

}  // namespace

Action AddSynthCommand(CLI::App& app) {
    auto o = std::make_shared<SynthCommandOptions>();
    std::string suites;
    for (const std::string& name : synth::SuiteNames())
        suites += (suites.empty() ? "" : ", ") + name;
    app.add_option("--suite", o->suite, "Suite to render: " + suites)->capture_default_str();
    app.add_option("--out", o->out, "Output folder (one PTB-layout sequence per subfolder)");
    app.add_option("--seed", o->seed, "Random seed (textures, layout, sensor noise)")
        ->capture_default_str();
    app.add_option("-j,--jobs", o->jobs, "Sequences rendered in parallel (default: all cores)")
        ->check(PositiveInteger());
    app.add_flag("--force", o->force, "Render even when the folder holds this suite already");
    app.add_flag("--exact-depth", o->exact_depth,
                 "No Kinect noise, edge loss, dropouts or range limit: depth = z rounded to mm");
    app.add_flag("--list", o->list,
                 "Print the suite's sequences as a Markdown table instead of rendering");
    return [o] {
        if (o->list) {
            PrintSuiteTable(o->suite, o->seed);
            return 0;
        }
        if (o->out.empty()) throw harness::Error("synth: --out is required (or --list)");
        synth::SynthParams params;
        params.seed = o->seed;
        params.threads = o->jobs;
        if (o->exact_depth) params.depth = synth::ExactDepthParams();
        if (!o->force && synth::IsSuiteCurrent(o->out, o->suite, params)) {
            std::cerr << "synth: " << o->out.string() << " already holds suite '" << o->suite
                      << "' (seed " << o->seed << "); --force renders it again\n";
            return 0;
        }
        synth::EnsureSynthesizedSuite(o->out, o->suite, params, std::cerr, o->force);
        return 0;
    };
}

}  // namespace rgbdbench::cli
