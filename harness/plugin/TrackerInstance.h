// One tracker instance created through a plugin's C ABI, with C++ ownership and errors.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "harness/dataset/Frame.h"
#include "harness/dataset/Sequence.h"
#include "harness/plugin/Plugin.h"
#include "metrics/Box.h"

namespace rgbdbench::harness {

// What the tracker said about one frame.
struct TrackerOutput {
    metrics::MaybeBox box;  // nullopt: reported absent
    double confidence = 0;
    std::vector<std::pair<std::string, double>> diagnostics;
};

class TrackerInstance {
public:
    // Throws Error with the plugin's message when create() fails.
    TrackerInstance(std::shared_ptr<const Plugin> plugin, const std::string& tracker_type,
                    const std::string& parameters_json);
    ~TrackerInstance();
    TrackerInstance(const TrackerInstance&) = delete;
    TrackerInstance& operator=(const TrackerInstance&) = delete;

    void Init(const Frame& frame, const Intrinsics& intrinsics, const metrics::Box& box);
    TrackerOutput Update(const Frame& frame, const Intrinsics& intrinsics);

private:
    std::string Describe() const;
    std::shared_ptr<const Plugin> plugin_;
    std::string tracker_type_;
    RgbdbenchInstance* instance_ = nullptr;
};

}  // namespace rgbdbench::harness
