// trax/trax: any tracker that speaks the VOT toolkit's TraX protocol, as an rgbdbench tracker.
// Each instance starts its own tracker process at init (so -j N runs N of them), sends it every
// frame and reads back its region (axis-aligned bounds; no area = absent), its "confidence"
// property (else 1 present, 0 absent) and any other numeric properties as diagnostics. A
// tracker that crashes, exits, hangs past timeout_s (startup_timeout_s for its start) or breaks the protocol fails the job with
// the reason and the tail of its stderr.
#pragma once

#include <memory>
#include <rgbdbench/plugin.hpp>
#include <string>
#include <vector>

#include "TrackerProcess.h"
#include "TraxClient.h"
#include "TraxParameters.h"

namespace rgbdbench::trax {

class TraxTracker final : public rgbdbench::Tracker {
public:
    explicit TraxTracker(const std::string& parameters_json);
    ~TraxTracker() override;
    void Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) override;
    rgbdbench::TrackResult Update(const RgbdbenchFrame& frame) override;

private:
    // The frame's images, one per channel the tracker asked for, in the format chosen for it.
    std::vector<std::string> Images(const RgbdbenchFrame& frame);
    TraxImageFormat ChooseFormat(TraxChannel channel, const RgbdbenchFrame& frame) const;
    rgbdbench::TrackResult ToResult(const TraxState& state) const;
    // Rethrows the failure of a session step as one message: what happened, then the tail.
    [[noreturn]] void Fail(const std::string& step, const std::exception& e);
    void Close();

    TraxParameters parameters_;
    std::unique_ptr<TrackerProcess> process_;
    std::unique_ptr<TraxClient> client_;
};

}  // namespace rgbdbench::trax
