// rgbdbench convert: write any dataset we read (PTB, STC, a rendered suite, VOT) in the VOT
// toolkit's layout, e.g. to run the VOT toolkit or pytracking on our rendered suite, or to check
// that both layouts give the same scores.
#include <iostream>
#include <memory>

#include "harness/cli/Commands.h"
#include "harness/common/Error.h"
#include "harness/dataset/Dataset.h"
#include "harness/dataset/VotWriter.h"

namespace rgbdbench::cli {

namespace {

struct ConvertCommandOptions {
    std::filesystem::path source;
    std::filesystem::path out;
    std::string to = "vot";
    std::string depth = "auto";
    std::vector<std::string> sequences;
};

}  // namespace

Action AddConvertCommand(CLI::App& app) {
    auto o = std::make_shared<ConvertCommandOptions>();
    app.add_option("source", o->source, "A dataset folder (PTB, STC or VOT layout) or one sequence")
        ->required();
    app.add_option("--out", o->out,
                   "New folder to write the dataset into (must not exist or be empty)")
        ->required();
    app.add_option("--to", o->to, "Layout to write")
        ->check(CLI::IsMember({"vot"}))
        ->capture_default_str();
    app.add_option("--depth", o->depth,
                   "PTB depth to read: auto (corrected_depth/ when present), raw or corrected")
        ->check(CLI::IsMember({"auto", "raw", "corrected"}))
        ->capture_default_str();
    app.add_option("--sequence", o->sequences, "Only these sequences (repeatable)");
    return [o] {
        harness::DatasetOptions options;
        options.path = o->source;
        options.depth = o->depth == "raw"         ? harness::DepthSource::kRaw
                        : o->depth == "corrected" ? harness::DepthSource::kCorrected
                                                  : harness::DepthSource::kAuto;
        options.sequences = o->sequences;
        const std::vector<harness::Sequence> sequences = harness::LoadDataset(options);
        harness::WriteVotDataset(sequences, o->out, std::cerr);
        std::cerr << "convert: wrote " << sequences.size() << " sequence"
                  << (sequences.size() == 1 ? "" : "s") << " in VOT layout to " << o->out.string()
                  << "\n";
        return 0;
    };
}

}  // namespace rgbdbench::cli
