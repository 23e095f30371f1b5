// Small synthetic datasets written to a temporary folder, and the path of the shared real data.
#pragma once

#include <filesystem>
#include <string>

namespace rgbdbench::testing {

// A fresh empty folder under the system temp dir, removed by the destructor.
class TemporaryFolder {
public:
    explicit TemporaryFolder(const std::string& tag);
    ~TemporaryFolder();
    const std::filesystem::path& Path() const { return path_; }

private:
    std::filesystem::path path_;
};

struct SyntheticSequenceSpec {
    std::string name = "square";
    int frames = 12;
    int width = 160, height = 120;
    int square_px = 30;
    int start_x = 40, start_y = 40;
    int shift_x_px = 2, shift_y_px = 1;  // motion per frame
    bool raw_ptb_depth = false;          // depth/ bit-rotated instead of corrected_depth/
    bool repeat_frames = true;           // frames.json repeats every other rgb entry, like PTB
    bool write_ground_truth = true;
};

// Writes a PTB-layout sequence: a textured square moving over a textured background at a depth
// closer than the background. Returns the sequence folder.
std::filesystem::path WritePtbSequence(const std::filesystem::path& parent,
                                       const SyntheticSequenceSpec& spec);

// The same content in STC layout (RGB/%08d.png, Depth/%08d.png, <seq>.txt ground truth).
std::filesystem::path WriteStcSequence(const std::filesystem::path& parent,
                                       const SyntheticSequenceSpec& spec);

// The same content in the VOT toolkit's layout, as the VOT-RGBD datasets ship it:
//  - kCdtb: a `sequence` file (channels.color=color/%08d.jpg, channels.depth=depth/%08d.png),
//    JPEG colour, groundtruth.txt with frame 2 as a polygon (the square's corners) and the
//    second-to-last frame "nan,nan,nan,nan", and full-occlusion.tag (set on that frame) and
//    camera-motion.tag (never set);
//  - kDepthTrack: DepthTrack's own release: no `sequence` file, color/%08d.jpg and
//    depth/%08d.png, groundtruth.txt with frame 3 as a VOT2020 mask and the second-to-last
//    frame "nan,nan,nan,nan", and occlusion.label (set on that frame).
// list.txt is the caller's (it lists the sequences of a dataset folder).
enum class VotShape { kCdtb, kDepthTrack };
std::filesystem::path WriteVotSequence(const std::filesystem::path& parent,
                                       const SyntheticSequenceSpec& spec, VotShape shape);

// Ground-truth box of frame i (x, y, w, h).
void SquareBox(const SyntheticSequenceSpec& spec, int frame, double box[4]);

// The repository's data/ (the colour-names table, STC ground truth and released results).
std::filesystem::path RepositoryDataDir();

// Large real data kept outside the repository (RGBDBENCH_SHARED_DATA, else the build's
// RGBDBENCH_SHARED_DATA_DIR: PTB bag1 and reference boxes), or "" when absent (tests then
// GTEST_SKIP with a message).
std::filesystem::path SharedDataDir();

void WriteText(const std::filesystem::path& path, const std::string& text);

// What the rgbdbench CLI (RGBDBENCH_CLI) printed and its exit code (-1: killed by a signal).
struct CliOutput {
    int exit_code = -1;
    std::string text;
};

// Runs `rgbdbench <arguments>` through the shell, from `folder` when given; the text is stdout
// with stderr merged in, or stdout alone when merge_stderr is false.
CliOutput RunCliCommand(const std::string& arguments, bool merge_stderr = true,
                        const std::filesystem::path& folder = {});

}  // namespace rgbdbench::testing
