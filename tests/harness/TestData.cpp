#include "TestData.h"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

namespace rgbdbench::testing {

namespace fs = std::filesystem;

TemporaryFolder::TemporaryFolder(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("rgbdbench-" + tag + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
}

TemporaryFolder::~TemporaryFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
}

void WriteText(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

CliOutput RunCliCommand(const std::string& arguments, bool merge_stderr, const fs::path& folder) {
    const std::string command = (folder.empty() ? "" : "cd '" + folder.string() + "' && ") +
                                std::string(RGBDBENCH_CLI) + " " + arguments +
                                (merge_stderr ? " 2>&1" : " 2>/dev/null");
    CliOutput out;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return out;
    char buffer[4096];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) out.text.append(buffer, n);
    const int status = pclose(pipe);
    out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

void SquareBox(const SyntheticSequenceSpec& spec, int frame, double box[4]) {
    box[0] = spec.start_x + spec.shift_x_px * frame;
    box[1] = spec.start_y + spec.shift_y_px * frame;
    box[2] = spec.square_px;
    box[3] = spec.square_px;
}

namespace {

void RenderFrame(const SyntheticSequenceSpec& spec, int frame, cv::Mat& bgr, cv::Mat& depth_mm) {
    std::mt19937 background_rng(7);
    std::uniform_int_distribution<int> value(0, 255);
    bgr.create(spec.height, spec.width, CV_8UC3);
    for (int y = 0; y < spec.height; ++y)
        for (int x = 0; x < spec.width; ++x)
            bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(value(background_rng) / 3),
                                                static_cast<uchar>(80 + (x * 3 + y) % 60),
                                                static_cast<uchar>(value(background_rng) / 4));
    depth_mm = cv::Mat(spec.height, spec.width, CV_16UC1, cv::Scalar(3000));
    double box[4];
    SquareBox(spec, frame, box);
    std::mt19937 target_rng(11);
    for (int dy = 0; dy < spec.square_px; ++dy)
        for (int dx = 0; dx < spec.square_px; ++dx) {
            const int x = static_cast<int>(box[0]) + dx, y = static_cast<int>(box[1]) + dy;
            const int r = value(target_rng);
            if (x < 0 || y < 0 || x >= spec.width || y >= spec.height) continue;
            const bool checker = ((dx / 5) + (dy / 5)) % 2 == 0;
            bgr.at<cv::Vec3b>(y, x) = checker ? cv::Vec3b(40, 40, static_cast<uchar>(200 + r / 5))
                                              : cv::Vec3b(230, static_cast<uchar>(r), 30);
            depth_mm.at<uint16_t>(y, x) = 1200;
        }
}

std::string BoxLine(const SyntheticSequenceSpec& spec, int frame) {
    double box[4];
    SquareBox(spec, frame, box);
    std::ostringstream line;
    line << box[0] << "," << box[1] << "," << box[2] << "," << box[3] << "\n";
    return line.str();
}

}  // namespace

fs::path WritePtbSequence(const fs::path& parent, const SyntheticSequenceSpec& spec) {
    const fs::path folder = parent / spec.name;
    const std::string depth_dir = spec.raw_ptb_depth ? "depth" : "corrected_depth";
    fs::create_directories(folder / "rgb");
    fs::create_directories(folder / depth_dir);
    std::ostringstream image_ts, image_id, depth_ts, depth_id;
    std::string gt;
    for (int i = 0; i < spec.frames; ++i) {
        // PTB repeats colour entries (ids 1,3,3,5,5,...): frame i shows colour file c(i).
        const int c = spec.repeat_frames ? (i == 0 ? 0 : ((i - 1) / 2) * 2 + 1) : i;
        cv::Mat bgr, depth;
        RenderFrame(spec, c, bgr, depth);
        const std::string rgb_name =
            "r-" + std::to_string(c * 1000) + "-" + std::to_string(c + 1) + ".png";
        if (!fs::exists(folder / "rgb" / rgb_name))
            cv::imwrite((folder / "rgb" / rgb_name).string(), bgr);
        RenderFrame(spec, i, bgr, depth);
        if (spec.raw_ptb_depth)
            for (auto it = depth.begin<uint16_t>(); it != depth.end<uint16_t>(); ++it)
                *it = static_cast<uint16_t>((*it << 3) | (*it >> 13));
        cv::imwrite((folder / depth_dir /
                     ("d-" + std::to_string(i * 1000 + 7) + "-" + std::to_string(i + 1) + ".png"))
                        .string(),
                    depth);
        const char* sep = i == 0 ? "" : ",";
        image_ts << sep << c * 1000;
        image_id << sep << c + 1;
        depth_ts << sep << i * 1000 + 7;
        depth_id << sep << i + 1;
        gt += BoxLine(spec, c);
    }
    std::ostringstream frames;
    frames << "{\"K\": [[575.8,0,80],[0,575.8,60],[0,0,1]], \"format\": \"OpenNI\", "
           << "\"imageTimestamp\": [" << image_ts.str() << "], \"imageFrameID\": ["
           << image_id.str() << "], \"depthTimestamp\": [" << depth_ts.str()
           << "], \"depthFrameID\": [" << depth_id.str() << "], \"length\": " << spec.frames << "}";
    WriteText(folder / "frames.json", frames.str());
    WriteText(folder / "init.txt", BoxLine(spec, 0));
    if (spec.write_ground_truth) WriteText(folder / (spec.name + ".txt"), gt);
    return folder;
}

fs::path WriteStcSequence(const fs::path& parent, const SyntheticSequenceSpec& spec) {
    const fs::path folder = parent / spec.name;
    fs::create_directories(folder / "RGB");
    fs::create_directories(folder / "Depth");
    std::string gt;
    for (int i = 0; i < spec.frames; ++i) {
        cv::Mat bgr, depth;
        RenderFrame(spec, i, bgr, depth);
        char name[32];
        std::snprintf(name, sizeof name, "%08d.png", i + 1);
        cv::imwrite((folder / "RGB" / name).string(), bgr);
        cv::imwrite((folder / "Depth" / name).string(), depth);
        gt += BoxLine(spec, i);
    }
    if (spec.write_ground_truth) WriteText(folder / (spec.name + ".txt"), gt);
    return folder;
}

fs::path WriteVotSequence(const fs::path& parent, const SyntheticSequenceSpec& spec,
                          VotShape shape) {
    const fs::path folder = parent / spec.name;
    fs::create_directories(folder / "color");
    fs::create_directories(folder / "depth");
    std::string gt, hidden_tag, never_tag;
    const int hidden = spec.frames - 2;
    for (int i = 0; i < spec.frames; ++i) {
        cv::Mat bgr, depth;
        RenderFrame(spec, i, bgr, depth);
        char name[32];
        std::snprintf(name, sizeof name, "%08d", i + 1);
        cv::imwrite((folder / "color" / (std::string(name) + ".jpg")).string(), bgr,
                    {cv::IMWRITE_JPEG_QUALITY, 95});
        cv::imwrite((folder / "depth" / (std::string(name) + ".png")).string(), depth);
        double b[4];
        SquareBox(spec, i, b);
        std::ostringstream row;
        if (i == hidden) {
            row << "nan,nan,nan,nan\n";
        } else if (shape == VotShape::kCdtb && i == 2) {
            row << b[0] << "," << b[1] << "," << b[0] + b[2] << "," << b[1] << "," << b[0] + b[2]
                << "," << b[1] + b[3] << "," << b[0] << "," << b[1] + b[3] << "\n";
        } else if (shape == VotShape::kDepthTrack && i == 3) {
            // A mask over the square's pixels: offset (x, y), size w x h, one run of ones.
            const int w = static_cast<int>(b[2]), h = static_cast<int>(b[3]);
            row << "m" << b[0] << "," << b[1] << "," << w << "," << h << ",0," << w * h << "\n";
        } else {
            row << b[0] << "," << b[1] << "," << b[2] << "," << b[3] << "\n";
        }
        gt += row.str();
        hidden_tag += i == hidden ? "1\n" : "0\n";
        never_tag += "0\n";
    }
    WriteText(folder / "groundtruth.txt", gt);
    if (shape == VotShape::kCdtb) {
        WriteText(folder / "sequence",
                  "channels.color=color/%08d.jpg\nchannels.depth=depth/%08d.png\nfps=30\n"
                  "format=default\nname=" +
                      spec.name + "\n");
        WriteText(folder / "full-occlusion.tag", hidden_tag);
        WriteText(folder / "camera-motion.tag", never_tag);
    } else {
        WriteText(folder / "occlusion.label", hidden_tag);
    }
    return folder;
}

fs::path RepositoryDataDir() { return RGBDBENCH_DATA_DIR; }

fs::path SharedDataDir() {
    if (const char* env = std::getenv("RGBDBENCH_SHARED_DATA")) return env;
    const fs::path path = RGBDBENCH_SHARED_DATA_DIR;
    return fs::is_directory(path) ? path : fs::path();
}

}  // namespace rgbdbench::testing
