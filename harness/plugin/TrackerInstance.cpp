#include "harness/plugin/TrackerInstance.h"

#include <cmath>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

namespace {

const char* PathOrNull(const std::filesystem::path& path) {
    return path.empty() ? nullptr : path.c_str();
}

RgbdbenchFrame ToAbiFrame(const Frame& frame, const Intrinsics& k) {
    RgbdbenchFrame abi{};
    abi.struct_size = sizeof(RgbdbenchFrame);
    abi.width = frame.rgb.cols;
    abi.height = frame.rgb.rows;
    abi.rgb = frame.rgb.ptr<uint8_t>();
    abi.rgb_stride_bytes = static_cast<int64_t>(frame.rgb.step[0]);
    if (!frame.depth.empty()) {
        abi.depth = frame.depth.ptr<uint16_t>();
        abi.depth_stride_bytes = static_cast<int64_t>(frame.depth.step[0]);
    }
    abi.intrinsics = {k.fx, k.fy, k.cx, k.cy};
    abi.frame_index = frame.index;
    abi.rgb_path = PathOrNull(frame.paths.rgb);
    if (!frame.depth.empty()) {
        abi.depth_path = PathOrNull(frame.paths.depth);
        abi.depth_file_encoding = frame.depth_encoding == DepthEncoding::kPtbBitRotated
                                      ? RGBDBENCH_DEPTH_FILE_PTB_BIT_ROTATED
                                      : RGBDBENCH_DEPTH_FILE_MILLIMETRES;
    }
    return abi;
}

}  // namespace

TrackerInstance::TrackerInstance(std::shared_ptr<const Plugin> plugin,
                                 const std::string& tracker_type,
                                 const std::string& parameters_json)
    : plugin_(std::move(plugin)), tracker_type_(tracker_type) {
    char error[4096] = "";
    RgbdbenchInstance* created = nullptr;
    const RgbdbenchStatus status = plugin_->Table().create(
        tracker_type.c_str(), parameters_json.c_str(), &created, error, sizeof error);
    error[sizeof error - 1] = '\0';
    if (status == RGBDBENCH_OK && created != nullptr) {
        instance_ = created;
        return;
    }
    if (created != nullptr) plugin_->Table().destroy(created);  // failed, yet made one
    const std::string why = error[0] ? error : "no reason given";
    if (status == RGBDBENCH_BAD_PARAMETERS)
        throw Error(Describe() + ": rejected its parameters: " + why);
    if (status == RGBDBENCH_OK)
        throw Error(Describe() + ": create reported success but gave no instance");
    throw Error(Describe() + ": create failed: " + why);
}

TrackerInstance::~TrackerInstance() {
    if (instance_ != nullptr) plugin_->Table().destroy(instance_);
}

std::string TrackerInstance::Describe() const { return plugin_->Name() + "/" + tracker_type_; }

void TrackerInstance::Init(const Frame& frame, const Intrinsics& intrinsics,
                           const metrics::Box& box) {
    const RgbdbenchFrame abi = ToAbiFrame(frame, intrinsics);
    if (plugin_->Table().init(instance_, &abi, {box.x, box.y, box.w, box.h}) != RGBDBENCH_OK)
        throw Error(Describe() + ": init failed on frame " + std::to_string(frame.index + 1) +
                    ": " + plugin_->Table().last_error(instance_));
}

TrackerOutput TrackerInstance::Update(const Frame& frame, const Intrinsics& intrinsics) {
    const RgbdbenchFrame abi = ToAbiFrame(frame, intrinsics);
    RgbdbenchResult result{};
    result.struct_size = sizeof(RgbdbenchResult);
    if (plugin_->Table().update(instance_, &abi, &result) != RGBDBENCH_OK)
        throw Error(Describe() + ": update failed on frame " + std::to_string(frame.index + 1) +
                    ": " + plugin_->Table().last_error(instance_));
    TrackerOutput output;
    output.confidence = result.confidence;
    const RgbdbenchBox& b = result.box;
    if (result.present) {
        output.box = metrics::Box{b.x, b.y, b.w, b.h};
        if (!metrics::IsWithinRange(*output.box) || b.w < 0 || b.h < 0)
            throw Error(Describe() + ": frame " + std::to_string(frame.index + 1) +
                        ": tracker reported an invalid box (non-finite, beyond +-1e9 px or "
                        "negative size)");
    }
    if (result.diagnostic_count < 0 ||
        (result.diagnostic_count > 0 &&
         (result.diagnostic_names == nullptr || result.diagnostic_values == nullptr)))
        throw Error(Describe() + ": frame " + std::to_string(frame.index + 1) +
                    ": diagnostic_count is " + std::to_string(result.diagnostic_count) +
                    (result.diagnostic_count < 0 ? "" : " but the diagnostic arrays are NULL"));
    output.diagnostics.reserve(static_cast<size_t>(result.diagnostic_count));
    for (int i = 0; i < result.diagnostic_count; ++i)
        output.diagnostics.emplace_back(
            result.diagnostic_names[i] ? result.diagnostic_names[i] : "unnamed",
            result.diagnostic_values[i]);
    return output;
}

}  // namespace rgbdbench::harness
