#include "harness/dataset/FrameLoader.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

void DecodePtbBitRotatedDepth(cv::Mat& depth) {
    CV_Assert(depth.type() == CV_16UC1);
    for (int y = 0; y < depth.rows; ++y) {
        auto* row = depth.ptr<uint16_t>(y);
        for (int x = 0; x < depth.cols; ++x) {
            const uint16_t v = row[x];
            row[x] = static_cast<uint16_t>((v >> 3) | ((v & 7) << 13));
        }
    }
}

namespace {

cv::Mat ReadImage(const std::filesystem::path& path, int flags) {
    cv::Mat image;
    try {
        image = cv::imread(path.string(), flags);
    } catch (const cv::Exception& e) {
        throw Error(path.string() + ": cannot decode image: " + e.what());
    }
    if (image.empty())
        throw Error(path.string() + (std::filesystem::exists(path)
                                         ? ": cannot decode image (corrupt or not a PNG)"
                                         : ": missing"));
    return image;
}

const char* DepthTypeName(int type) {
    switch (CV_MAT_DEPTH(type)) {
        case CV_8U: return "8-bit";
        case CV_16U: return "16-bit";
        default: return "non-integer";
    }
}

}  // namespace

Frame FrameLoader::Load(int index) {
    if (index < 0 || index >= sequence_.FrameCount())
        throw Error(sequence_.name + ": frame " + std::to_string(index) + " out of range");
    const FramePaths& paths = sequence_.frames[static_cast<size_t>(index)];
    Frame frame;
    frame.index = index;
    frame.paths = paths;
    frame.depth_encoding = sequence_.depth_encoding;
    if (paths.rgb != last_rgb_path_) {
        cv::Mat bgr = ReadImage(paths.rgb, cv::IMREAD_COLOR);
        cv::Mat rgb;  // fresh buffer: earlier frames may still share the previous one
        cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
        last_rgb_ = rgb;
        last_rgb_path_ = paths.rgb;
    }
    frame.rgb = last_rgb_;
    if (!paths.depth.empty()) {
        if (paths.depth != last_depth_path_) {
            cv::Mat depth = ReadImage(paths.depth, cv::IMREAD_UNCHANGED);
            if (depth.type() != CV_16UC1)
                throw Error(paths.depth.string() + ": depth must be 16-bit single-channel, found " +
                            DepthTypeName(depth.type()) + " with " +
                            std::to_string(depth.channels()) + " channel(s)");
            if (sequence_.depth_encoding == DepthEncoding::kPtbBitRotated)
                DecodePtbBitRotatedDepth(depth);
            last_depth_ = depth;
            last_depth_path_ = paths.depth;
        }
        frame.depth = last_depth_;
        if (frame.depth.size() != frame.rgb.size())
            throw Error(paths.depth.string() + ": depth is " + std::to_string(frame.depth.cols) +
                        "x" + std::to_string(frame.depth.rows) + " but " + paths.rgb.string() +
                        " is " + std::to_string(frame.rgb.cols) + "x" +
                        std::to_string(frame.rgb.rows));
    }
    return frame;
}

}  // namespace rgbdbench::harness
