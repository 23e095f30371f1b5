#include "harness/run/JobRunner.h"

#include <rgbdbench/version.h>
#include <chrono>
#include <cmath>
#include <ctime>

#include "harness/common/Error.h"
#include "harness/dataset/FramePrefetcher.h"
#include "harness/plugin/TrackerInstance.h"

namespace rgbdbench::harness {

namespace {

std::string UtcNow() {
    const std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return text;
}

void CheckInitBox(const Sequence& sequence, const Frame& frame) {
    const metrics::Box& b = sequence.init_box;
    const bool inside = b.w > 0 && b.h > 0 && b.x < frame.rgb.cols && b.y < frame.rgb.rows &&
                        b.x + b.w > 0 && b.y + b.h > 0;
    if (!inside)
        throw Error(sequence.name + ": initial box (" + std::to_string(b.x) + ", " +
                    std::to_string(b.y) + ", " + std::to_string(b.w) + ", " + std::to_string(b.h) +
                    ") is empty or outside the " + std::to_string(frame.rgb.cols) + "x" +
                    std::to_string(frame.rgb.rows) + " image");
}

double SecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

JobResult JobResultFor(const Job& job) {
    const Variant& variant = *job.variant;
    JobResult result;
    result.job_key = job.key;
    result.experiment = job.experiment;
    result.variant = variant.name;
    result.plugin = variant.plugin->Name();
    result.plugin_version = variant.plugin->Version();
    result.plugin_file = variant.plugin->Path().string();
    result.plugin_hash = variant.plugin->BinaryHash();
    result.tracker_type = variant.tracker_type;
    result.parameters = job.parameters;
    result.dataset = job.dataset;
    result.sequence = job.sequence->name;
    result.sequence_fingerprint = job.sequence_fingerprint;
    result.harness_version = kVersion;
    result.created_utc = UtcNow();
    return result;
}

JobResult RunJob(const Job& job, int read_ahead_frames, const std::function<void()>& on_frame) {
    const Variant& variant = *job.variant;
    const Sequence& sequence = *job.sequence;
    JobResult result = JobResultFor(job);
    try {
        const int n = sequence.FrameCount();
        TrackerInstance tracker(variant.plugin, variant.tracker_type, job.parameters.dump());
        FramePrefetcher frames(sequence, n, read_ahead_frames);
        result.boxes.reserve(static_cast<size_t>(n));
        for (int i = 0; i < n; ++i) {
            const Frame frame = frames.Next();
            if (i == 0) {
                CheckInitBox(sequence, frame);
                const auto start = std::chrono::steady_clock::now();
                tracker.Init(frame, sequence.intrinsics, sequence.init_box);
                result.time_s.push_back(SecondsSince(start));
                result.boxes.emplace_back(sequence.init_box);
                result.confidence.push_back(1.0);
            } else {
                const auto start = std::chrono::steady_clock::now();
                TrackerOutput output = tracker.Update(frame, sequence.intrinsics);
                result.time_s.push_back(SecondsSince(start));
                result.boxes.push_back(output.box);
                result.confidence.push_back(output.confidence);
                for (const auto& [name, value] : output.diagnostics) {
                    auto& values = result.diagnostics[name];
                    values.resize(static_cast<size_t>(i), std::nan(""));  // frames without it
                    values.push_back(value);
                }
            }
            if (on_frame) on_frame();
        }
        for (auto& [name, values] : result.diagnostics)
            values.resize(static_cast<size_t>(n), std::nan(""));
        result.ok = true;
    } catch (const std::exception& e) {
        result.ok = false;
        result.error = e.what();
        result.boxes.clear();
        result.confidence.clear();
        result.time_s.clear();
        result.diagnostics.clear();
    }
    return result;
}

}  // namespace rgbdbench::harness
