// rgbdbench show: a contact sheet PNG of one sequence (RGB beside colour-mapped depth), or with
// --video a tracking video of every frame, with the ground truth and, from a run folder, every
// variant's boxes drawn.
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>

#include "harness/cli/Commands.h"
#include "harness/common/Error.h"
#include "harness/dataset/Dataset.h"
#include "harness/results/ResultStore.h"
#include "harness/synth/ContactSheet.h"
#include "harness/synth/TrackingVideo.h"

namespace rgbdbench::cli {

namespace {

struct ShowCommandOptions {
    std::filesystem::path sequence;
    std::filesystem::path out;
    std::filesystem::path results;
    std::filesystem::path video;
    synth::ContactSheetParams sheet;
    synth::TrackingVideoParams video_params;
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
    app.add_option("sequence", o->sequence, "A sequence folder (PTB, STC or VOT layout)")
        ->required();
    auto* out = app.add_option("--out", o->out, "Contact sheet PNG to write");
    auto* video = app.add_option("--video", o->video,
                                 "Tracking video to write instead (.mp4 or .avi): every frame, RGB "
                                 "beside depth, with every variant's box");
    out->excludes(video);
    app.add_option("--results", o->results,
                   "Run folder: draw every variant's boxes on this sequence");
    app.add_option("--fps", o->video_params.fps, "Frames per second of the video")
        ->capture_default_str()
        ->check(CLI::Range(0.1, 240.0));
    app.add_option("--frames", o->sheet.frames, "Frames shown, sampled evenly")
        ->capture_default_str()
        ->check(PositiveInteger());
    app.add_option("--columns", o->sheet.columns, "Tiles per row")
        ->capture_default_str()
        ->check(PositiveInteger());
    auto* scale =
        app.add_option("--scale", o->sheet.scale, "Scale of each image (default 0.5; 1 in a video)")
            ->check(CLI::Range(0.05, 2.0));
    return [o, scale] {
        if (o->out.empty() == o->video.empty())
            throw harness::Error("show: give --out SHEET.png or --video OUT.mp4");
        harness::DatasetOptions options;
        options.path = o->sequence;
        const std::vector<harness::Sequence> sequences = harness::LoadDataset(options);
        if (sequences.size() != 1)
            throw harness::Error(o->sequence.string() + ": expected one sequence, found " +
                                 std::to_string(sequences.size()));
        std::vector<synth::TrackerBoxes> trackers;
        if (!o->results.empty()) trackers = ReadRunBoxes(o->results, sequences.front().name);
        if (!o->video.empty()) {
            if (scale->count() > 0) o->video_params.scale = o->sheet.scale;
            synth::WriteTrackingVideo(sequences.front(), trackers, o->video_params, o->video);
            std::cerr << "show: wrote " << o->video.string() << " ("
                      << sequences.front().FrameCount() << " frames at " << o->video_params.fps
                      << " fps)\n";
            return 0;
        }
        const cv::Mat sheet = synth::MakeContactSheet(sequences.front(), trackers, o->sheet);
        if (o->out.has_parent_path()) std::filesystem::create_directories(o->out.parent_path());
        if (!cv::imwrite(o->out.string(), sheet, {cv::IMWRITE_PNG_COMPRESSION, 9}))
            throw harness::Error(o->out.string() + ": cannot write the contact sheet");
        std::cerr << "show: wrote " << o->out.string() << " (" << sheet.cols << "x" << sheet.rows
                  << ")\n";
        return 0;
    };
}

}  // namespace rgbdbench::cli
