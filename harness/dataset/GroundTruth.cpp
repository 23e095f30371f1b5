#include "harness/dataset/GroundTruth.h"

#include "harness/common/Error.h"
#include "harness/dataset/BoxFile.h"

namespace rgbdbench::harness {

void AttachGroundTruth(Sequence& sequence, const std::vector<std::filesystem::path>& own,
                       const DatasetOptions& options) {
    struct Candidate {
        std::filesystem::path path;
        BoxFormat format;
        std::string note;
    };
    // The dataset entry's "ground_truth" is an explicit choice: it wins over the sequence's own
    // file (and a sequence it has no file for is an error, below).
    std::vector<Candidate> candidates;
    if (!options.ground_truth_dir.empty()) {
        for (const char* prefix : {"", "GT_"})
            candidates.push_back(
                {options.ground_truth_dir / (std::string(prefix) + sequence.name + ".txt"),
                 options.ground_truth_format, options.ground_truth_note});
    } else {
        for (const auto& path : own) candidates.push_back({path, BoxFormat::kXYWH, ""});
    }
    for (const auto& candidate : candidates) {
        if (!std::filesystem::exists(candidate.path)) continue;
        BoxFileOptions box_options;
        box_options.format = candidate.format;
        std::vector<metrics::MaybeBox> boxes = ReadBoxFile(candidate.path, box_options);
        const int frames = sequence.FrameCount();
        if (static_cast<int>(boxes.size()) != frames)
            throw Error(candidate.path.string() + ": ground truth has " +
                        std::to_string(boxes.size()) + " lines but the sequence has " +
                        std::to_string(frames) + " frames" +
                        (static_cast<int>(boxes.size()) > frames
                             ? " (the frame list is shorter than the ground truth)"
                             : ""));
        sequence.ground_truth = std::move(boxes);
        sequence.ground_truth_file = candidate.path;
        sequence.ground_truth_note = candidate.note;
        return;
    }
    if (!options.ground_truth_dir.empty())
        throw Error(options.ground_truth_dir.string() + ": no ground truth file for sequence '" +
                    sequence.name + "' (looked for " + sequence.name + ".txt and GT_" +
                    sequence.name + ".txt)");
}

}  // namespace rgbdbench::harness
