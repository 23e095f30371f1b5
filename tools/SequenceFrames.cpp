#include "SequenceFrames.h"

#include <opencv2/imgcodecs.hpp>

#include "harness/dataset/Dataset.h"

namespace rgbdbench::tools {

std::vector<harness::Sequence> LoadSequences(const std::filesystem::path& folder) {
    harness::DatasetOptions options;
    options.path = folder;
    return harness::LoadDataset(options);
}

RgbdbenchFrame AbiFrame(const harness::Frame& frame, const harness::Sequence& sequence) {
    RgbdbenchFrame f{};
    f.width = frame.rgb.cols;
    f.height = frame.rgb.rows;
    f.rgb = frame.rgb.data;
    f.rgb_stride_bytes = static_cast<int64_t>(frame.rgb.step);
    if (!frame.depth.empty()) {
        f.depth = reinterpret_cast<const uint16_t*>(frame.depth.data);
        f.depth_stride_bytes = static_cast<int64_t>(frame.depth.step);
    }
    f.intrinsics = {sequence.intrinsics.fx, sequence.intrinsics.fy, sequence.intrinsics.cx,
                    sequence.intrinsics.cy};
    f.frame_index = frame.index;
    return f;
}

cv::Mat SuiteMask(const harness::Sequence& sequence, int index) {
    const std::string name = sequence.frames[static_cast<size_t>(index)].rgb.stem().string();
    const std::string id = name.substr(name.rfind('-') + 1);
    const auto path = sequence.root / "mask" / ("m-" + id + ".png");
    if (!std::filesystem::exists(path)) return cv::Mat();
    return cv::imread(path.string(), cv::IMREAD_GRAYSCALE) > 127;
}

std::string OtrVariantParameters(bool preimage, const std::string& extra_members) {
    std::string json = std::string("{\"preimage\": ") + (preimage ? "true" : "false") +
                       ", \"view_specific\": false";
    if (!extra_members.empty()) json += ", " + extra_members;
    return json + "}";
}

}  // namespace rgbdbench::tools
