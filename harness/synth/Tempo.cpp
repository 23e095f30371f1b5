#include "harness/synth/Tempo.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include "harness/synth/Props.h"

namespace rgbdbench::synth {

std::vector<int> UnevenSourceFrames(uint32_t seed, const std::string& name, int default_frames,
                                    int source_frames) {
    if (default_frames < 2 || source_frames < 2)
        throw std::invalid_argument(
            "UnevenSourceFrames: " + name + " needs at least 2 frames (default " +
            std::to_string(default_frames) + ", source " + std::to_string(source_frames) + ")");
    Rng rng(NameSeed(seed, name + "/tempo"));
    std::uniform_real_distribution<double> length(kUnevenShortest, kUnevenLongest);
    std::uniform_real_distribution<double> log_speed(std::log(kUnevenSlowest),
                                                     std::log(kUnevenFastest));
    const int frames = std::max(2, static_cast<int>(std::lround(default_frames * length(rng))));
    std::vector<double> speed(kUnevenSegments);
    for (double& v : speed) v = std::exp(log_speed(rng));
    // The path's elapsed fraction at output time u in [0, 1]: the integral of the
    // piecewise-constant speed, over its whole integral.
    std::vector<double> at_start(kUnevenSegments + 1, 0.0);
    for (int k = 0; k < kUnevenSegments; ++k) at_start[k + 1] = at_start[k] + speed[k];
    const double total = at_start.back();
    std::vector<int> source(static_cast<size_t>(frames));
    for (int j = 0; j < frames; ++j) {
        const double u = static_cast<double>(j) / (frames - 1) * kUnevenSegments;
        const int k = std::min(kUnevenSegments - 1, static_cast<int>(u));
        const double elapsed = (at_start[k] + (u - k) * speed[k]) / total;
        source[static_cast<size_t>(j)] = std::clamp(
            static_cast<int>(std::lround(elapsed * (source_frames - 1))), 0, source_frames - 1);
    }
    source.front() = 0;
    source.back() = source_frames - 1;
    return source;
}

SequenceScript Retimed(SequenceScript inner, std::vector<int> source_frames) {
    for (int f : source_frames)
        if (f < 0 || f >= inner.frame_count)
            throw std::invalid_argument("Retimed: " + inner.name + " has no frame " +
                                        std::to_string(f));
    auto frames = std::make_shared<const std::vector<int>>(std::move(source_frames));
    SequenceScript out = std::move(inner);
    out.frame_count = static_cast<int>(frames->size());
    out.frame_at = [at = std::move(out.frame_at), frames](int i) {
        return at((*frames)[static_cast<size_t>(i)]);
    };
    return out;
}

}  // namespace rgbdbench::synth
