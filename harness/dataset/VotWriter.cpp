#include "harness/dataset/VotWriter.h"

#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "harness/common/AtomicFile.h"
#include "harness/common/Error.h"
#include "harness/dataset/FrameLoader.h"
#include "harness/dataset/VotRegion.h"

namespace rgbdbench::harness {

namespace fs = std::filesystem;

namespace {

std::string Shortest(double value) {
    char text[32];
    const auto written = std::to_chars(text, text + sizeof text, value);
    return std::string(text, written.ptr);
}

std::string FrameName(size_t index, const std::string& extension) {
    char name[32];
    std::snprintf(name, sizeof name, "%08zu", index + 1);
    return name + extension;
}

// The extension every colour frame shares when it is one the toolkit reads, else "".
std::string CommonColorExtension(const Sequence& sequence) {
    const std::string first = sequence.frames.front().rgb.extension().string();
    if (first != ".png" && first != ".jpg") return "";
    for (const FramePaths& frame : sequence.frames)
        if (frame.rgb.extension() != first) return "";
    return first;
}

void Copy(const fs::path& from, const fs::path& to) {
    std::error_code error;
    fs::copy_file(from, to, fs::copy_options::none, error);
    if (error) throw Error(to.string() + ": cannot copy " + from.string() + ": " + error.message());
}

void WritePng(const fs::path& path, const cv::Mat& image) {
    bool written = false;
    try {
        written = cv::imwrite(path.string(), image);
    } catch (const cv::Exception& e) {
        throw Error(path.string() + ": cannot write: " + e.what());
    }
    if (!written) throw Error(path.string() + ": cannot write");
}

void CheckWritable(const Sequence& sequence) {
    if (!sequence.HasGroundTruth())
        throw Error(sequence.root.string() + ": sequence '" + sequence.name +
                    "' has no ground truth; the VOT layout initialises from the first "
                    "ground-truth region and has no other place for the initial box");
    const metrics::MaybeBox& first = sequence.ground_truth.front();
    const metrics::Box& init = sequence.init_box;
    if (!first || first->x != init.x || first->y != init.y || first->w != init.w ||
        first->h != init.h)
        throw Error(sequence.root.string() + ": the initial box of '" + sequence.name +
                    "' is not its first ground-truth box; in the VOT layout it would be");
    for (const std::string& category : sequence.categories)
        if (category.empty() || category.find_first_of("/\\") != std::string::npos ||
            category == "." || category == "..")
            throw Error(sequence.root.string() + ": category '" + category + "' of '" +
                        sequence.name + "' cannot be a tag file name");
}

void WriteSequence(const Sequence& sequence, const fs::path& folder) {
    fs::create_directories(folder / "color");
    const bool has_depth = !sequence.frames.front().depth.empty();
    if (has_depth) fs::create_directories(folder / "depth");
    const std::string color_extension = CommonColorExtension(sequence);
    const bool copy_depth = sequence.depth_encoding == DepthEncoding::kMillimetres &&
                            sequence.frames.front().depth.extension() == ".png";
    FrameLoader loader(sequence);
    for (size_t i = 0; i < sequence.frames.size(); ++i) {
        const FramePaths& frame = sequence.frames[i];
        const bool decode = color_extension.empty() || (has_depth && !copy_depth);
        Frame decoded;
        if (decode) decoded = loader.Load(static_cast<int>(i));
        if (!color_extension.empty()) {
            Copy(frame.rgb, folder / "color" / FrameName(i, color_extension));
        } else {
            cv::Mat bgr;
            cv::cvtColor(decoded.rgb, bgr, cv::COLOR_RGB2BGR);
            WritePng(folder / "color" / FrameName(i, ".png"), bgr);
        }
        if (!has_depth) continue;
        if (copy_depth) Copy(frame.depth, folder / "depth" / FrameName(i, ".png"));
        else WritePng(folder / "depth" / FrameName(i, ".png"), decoded.depth);
    }

    std::string groundtruth;
    for (const metrics::MaybeBox& box : sequence.ground_truth)
        groundtruth += FormatVotRectangle(box) + "\n";
    WriteFileAtomically(folder / "groundtruth.txt", groundtruth);

    std::map<std::string, std::vector<bool>> tags = sequence.frame_tags;
    for (const std::string& category : sequence.categories)
        if (!tags.count(category)) tags[category].assign(sequence.frames.size(), true);
    for (const auto& [name, flags] : tags) {
        std::string text;
        for (bool flag : flags) text += flag ? "1\n" : "0\n";
        WriteFileAtomically(folder / (name + ".tag"), text);
    }

    const Intrinsics& k = sequence.intrinsics;
    std::string properties = "channels.color=color/%08d" +
                             (color_extension.empty() ? std::string(".png") : color_extension) +
                             "\n";
    if (has_depth) properties += "channels.depth=depth/%08d.png\n";
    properties += "format=default\nfps=30\nname=" + sequence.name +
                  "\nlength=" + std::to_string(sequence.frames.size()) + "\n";
    if (sequence.image_size.Known())
        properties += "width=" + std::to_string(sequence.image_size.width) +
                      "\nheight=" + std::to_string(sequence.image_size.height) + "\n";
    properties += "intrinsics=" + Shortest(k.fx) + "," + Shortest(k.fy) + "," + Shortest(k.cx) +
                  "," + Shortest(k.cy) + "\n";
    properties += "source=" + sequence.dataset + ":" + sequence.root.string() + "\n";
    WriteFileAtomically(folder / "sequence", properties);
}

}  // namespace

void WriteVotDataset(const std::vector<Sequence>& sequences, const fs::path& out,
                     std::ostream& log) {
    if (sequences.empty()) throw Error(out.string() + ": no sequences to write");
    if (fs::exists(out) && !(fs::is_directory(out) && fs::is_empty(out)))
        throw Error(out.string() + ": exists and is not empty (the VOT dataset is written into a "
                                   "new folder; nothing is overwritten)");
    std::set<std::string> names;
    for (const Sequence& sequence : sequences) {
        CheckWritable(sequence);
        if (!names.insert(sequence.name).second)
            throw Error(out.string() + ": two sequences are named '" + sequence.name + "'");
    }
    const fs::path partial =
        out.parent_path() / (out.filename().string() + ".partial-" + std::to_string(getpid()));
    fs::remove_all(partial);  // ours: named with this process's id
    fs::create_directories(partial);
    try {
        std::string list;
        for (const Sequence& sequence : sequences) {
            log << "convert: " << sequence.name << " (" << sequence.FrameCount() << " frames)\n";
            WriteSequence(sequence, partial / sequence.name);
            list += sequence.name + "\n";
        }
        WriteFileAtomically(partial / "list.txt", list);
        if (fs::exists(out)) fs::remove(out);  // the empty folder checked above
        fs::rename(partial, out);
    } catch (...) {
        std::error_code ignored;
        fs::remove_all(partial, ignored);
        throw;
    }
}

}  // namespace rgbdbench::harness
