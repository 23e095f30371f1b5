#include "harness/results/JobKey.h"

#include <filesystem>

#include "harness/common/Hash.h"
#include "harness/results/JobResult.h"

namespace rgbdbench::harness {

std::string SequenceFingerprint(const Sequence& sequence) {
    Hasher hasher;
    hasher.Add(sequence.name).Add(static_cast<std::uint64_t>(sequence.frames.size()));
    for (const FramePaths& paths : sequence.frames) {
        for (const auto* path : {&paths.rgb, &paths.depth}) {
            hasher.Add(path->filename().string());
            std::error_code ec;
            const auto size = path->empty() ? 0 : std::filesystem::file_size(*path, ec);
            hasher.Add(static_cast<std::uint64_t>(ec ? 0 : size));
        }
    }
    hasher.Add(static_cast<std::uint64_t>(sequence.depth_encoding));
    const Intrinsics& k = sequence.intrinsics;
    const metrics::Box& b = sequence.init_box;
    for (double v : {k.fx, k.fy, k.cx, k.cy, b.x, b.y, b.w, b.h})
        hasher.Add(nlohmann::json(v).dump());
    return hasher.Hex();
}

std::string ComputeJobKey(const std::string& plugin_hash, const std::string& tracker_type,
                          const nlohmann::json& parameters,
                          const std::string& sequence_fingerprint) {
    Hasher hasher;
    hasher.Add("rgbdbench-job").Add(static_cast<std::uint64_t>(kJobResultFormatVersion));
    hasher.Add(plugin_hash).Add("\n").Add(tracker_type).Add("\n").Add(parameters.dump()).Add("\n");
    hasher.Add(sequence_fingerprint);
    return hasher.Hex();
}

}  // namespace rgbdbench::harness
