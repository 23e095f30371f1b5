#include "harness/dataset/StcDataset.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "harness/common/Error.h"
#include "harness/dataset/GroundTruth.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;

bool IsStcSequence(const fs::path& folder) {
    return fs::is_directory(folder / "RGB") && fs::is_directory(folder / "Depth");
}

namespace {

// Indices of the files named %08d.png in a folder, sorted.
std::vector<long> NumberedPngs(const fs::path& folder) {
    std::vector<long> indices;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name.size() != 12 || name.substr(8) != ".png") continue;
        if (!std::all_of(name.begin(), name.begin() + 8,
                         [](unsigned char c) { return std::isdigit(c); }))
            continue;
        indices.push_back(std::stol(name.substr(0, 8)));
    }
    std::sort(indices.begin(), indices.end());
    return indices;
}

std::string Numbered(long index) {
    char name[32];
    std::snprintf(name, sizeof name, "%08ld.png", index);
    return name;
}

}  // namespace

Sequence LoadStcSequence(const fs::path& folder, const DatasetOptions& options) {
    Sequence sequence;
    sequence.name = folder.filename().string();
    sequence.dataset = "stc";
    sequence.root = folder;
    sequence.depth_encoding = DepthEncoding::kMillimetres;
    sequence.intrinsics = options.intrinsics ? *options.intrinsics : kDefaultIntrinsics;

    const std::vector<long> rgb = NumberedPngs(folder / "RGB");
    if (rgb.empty()) throw Error((folder / "RGB").string() + ": no %08d.png frames");
    // Frames must be numbered without gaps; a gap is a missing frame, not a shorter sequence.
    for (size_t i = 1; i < rgb.size(); ++i)
        if (rgb[i] != rgb[i - 1] + 1)
            throw Error((folder / "RGB" / Numbered(rgb[i - 1] + 1)).string() +
                        ": missing (frames are numbered " + std::to_string(rgb.front()) + ".." +
                        std::to_string(rgb.back()) + ")");
    for (long index : rgb) {
        FramePaths paths{folder / "RGB" / Numbered(index), folder / "Depth" / Numbered(index)};
        if (!fs::is_regular_file(paths.depth))
            throw Error(paths.depth.string() + ": missing (its RGB frame exists)");
        sequence.frames.push_back(std::move(paths));
    }

    AttachGroundTruth(sequence,
                      {folder / "groundtruth.txt", folder / (sequence.name + ".txt"),
                       folder / ("GT_" + sequence.name + ".txt")},
                      options);
    if (!sequence.HasGroundTruth())
        throw Error(folder.string() +
                    ": no ground truth (STC takes the initial box from its first "
                    "row; looked for groundtruth.txt, " +
                    sequence.name + ".txt, GT_" + sequence.name + ".txt and ground_truth_dir)");
    if (!sequence.ground_truth.front())
        throw Error(sequence.ground_truth_file.string() + ":1: the first row (initial box) is NaN");
    sequence.init_box = *sequence.ground_truth.front();
    return sequence;
}

}  // namespace rgbdbench::harness
