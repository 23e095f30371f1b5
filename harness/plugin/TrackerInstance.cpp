#include "harness/plugin/TrackerInstance.h"

#include <cmath>

#include "harness/common/Error.h"

namespace rgbdbench::harness {

namespace {

RgbdbenchFrame ToAbiFrame(const Frame& frame, const Intrinsics& k) {
    RgbdbenchFrame abi{};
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
    return abi;
}

}  // namespace

TrackerInstance::TrackerInstance(std::shared_ptr<const Plugin> plugin,
                                 const std::string& tracker_type,
                                 const std::string& parameters_json)
    : plugin_(std::move(plugin)), tracker_type_(tracker_type) {
    char error[2048] = "";
    instance_ = plugin_->Table().create(tracker_type.c_str(), parameters_json.c_str(), error,
                                        sizeof error);
    if (instance_ == nullptr)
        throw Error(Describe() + ": create failed: " + (error[0] ? error : "no reason given"));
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
    if (result.diagnostic_count < 0 || result.diagnostic_count > RGBDBENCH_MAX_DIAGNOSTICS)
        throw Error(Describe() + ": frame " + std::to_string(frame.index + 1) +
                    ": diagnostic_count out of range");
    for (int i = 0; i < result.diagnostic_count; ++i)
        output.diagnostics.emplace_back(
            result.diagnostic_names[i] ? result.diagnostic_names[i] : "unnamed",
            result.diagnostic_values[i]);
    return output;
}

}  // namespace rgbdbench::harness
