// rgbdbench show: a contact sheet PNG of one sequence (RGB beside colour-mapped depth), with the
// ground truth and, from a run folder, every variant's boxes drawn.
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "harness/cli/Commands.h"
#include "harness/common/Error.h"
#include "harness/dataset/Dataset.h"
#include "harness/results/ResultStore.h"
#include "harness/synth/ContactSheet.h"

namespace rgbdbench::cli {

namespace {

struct ShowCommandOptions {
    std::filesystem::path sequence;
    std::filesystem::path out;
    std::filesystem::path results;
    synth::ContactSheetParams sheet;
};

// Every variant's boxes on this sequence from a run folder (variants without a result are left
// out, with a note).
std::vector<synth::TrackerBoxes> ReadRunBoxes(const std::filesystem::path& run,
                                              const std::string& sequence) {
    const harness::ResultStore store(run);
    const harness::RunManifest manifest = store.ReadManifest();
    std::string dataset;
    for (const auto& s : manifest.sequences)
        if (s.name == sequence) dataset = s.dataset;
    if (dataset.empty())
        throw harness::Error(run.string() + ": the run has no sequence named '" + sequence + "'");
    std::vector<synth::TrackerBoxes> trackers;
    for (const auto& v : manifest.variants) {
        const auto result = store.ReadJob(store.JobPath(v.id, dataset, sequence));
        if (!result) {
            std::cerr << "show: no result of " << v.name << " on " << sequence << "\n";
            continue;
        }
        trackers.push_back({v.name, result->boxes});
    }
    return trackers;
}

}  // namespace

Action AddShowCommand(CLI::App& app) {
    auto o = std::make_shared<ShowCommandOptions>();
    app.add_option("sequence", o->sequence, "A sequence folder (PTB or STC layout)")->required();
    app.add_option("--out", o->out, "Contact sheet PNG to write")->required();
    app.add_option("--results", o->results, "Run folder: draw every variant's boxes on this sequence");
    app.add_option("--frames", o->sheet.frames, "Frames shown, sampled evenly")->capture_default_str()
        ->check(PositiveInteger());
    app.add_option("--columns", o->sheet.columns, "Tiles per row")->capture_default_str()
        ->check(PositiveInteger());
    app.add_option("--scale", o->sheet.scale, "Scale of each image")->capture_default_str()
        ->check(CLI::Range(0.05, 2.0));
    return [o] {
        harness::DatasetOptions options;
        options.path = o->sequence;
        const std::vector<harness::Sequence> sequences = harness::LoadDataset(options);
        if (sequences.size() != 1)
            throw harness::Error(o->sequence.string() + ": expected one sequence, found " +
                                 std::to_string(sequences.size()));
        std::vector<synth::TrackerBoxes> trackers;
        if (!o->results.empty()) trackers = ReadRunBoxes(o->results, sequences.front().name);
        const cv::Mat sheet = synth::MakeContactSheet(sequences.front(), trackers, o->sheet);
        if (o->out.has_parent_path()) std::filesystem::create_directories(o->out.parent_path());
        if (!cv::imwrite(o->out.string(), sheet, {cv::IMWRITE_PNG_COMPRESSION, 9}))
            throw harness::Error(o->out.string() + ": cannot write the contact sheet");
        std::cerr << "show: wrote " << o->out.string() << " (" << sheet.cols << "x" << sheet.rows << ")\n";
        return 0;
    };
}

}  // namespace rgbdbench::cli
