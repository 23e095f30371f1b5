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

// Ground-truth box of frame i (x, y, w, h).
void SquareBox(const SyntheticSequenceSpec& spec, int frame, double box[4]);

// ../shared/data, or "" when absent (tests then GTEST_SKIP with a message).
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
