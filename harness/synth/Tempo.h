// An uneven tempo for a rendered sequence: the "uneven" suite plays each of the default suite's
// motions along the same path but at a speed that changes within the sequence (bursts and
// near-pauses), seeded per sequence, and over a seeded length. It is a check of whether a result
// holds when the motions' timing is one nobody tuned to (Suite.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/synth/Suite.h"

namespace rgbdbench::synth {

// The tempo's shape: the output is split into kUnevenSegments equal stretches of frames, each
// played at its own speed drawn log-uniformly from [kUnevenSlowest, kUnevenFastest] (relative:
// the speeds are then scaled so that the path ends on the last frame, and two stretches may
// differ by up to kUnevenFastest / kUnevenSlowest); the output has default_frames * L frames,
// L uniform in [kUnevenShortest, kUnevenLongest]. Against the default's even speed a stretch
// moves at 0.11-5.5 times it at the bounds.
constexpr int kUnevenSegments = 6;
constexpr double kUnevenSlowest = 1.0 / 3.0;
constexpr double kUnevenFastest = 3.0;
constexpr double kUnevenShortest = 0.7;
constexpr double kUnevenLongest = 1.2;
// The inner script is built this many times finer than the default, so that a slow stretch
// moves on most frames; the slowest (below a quarter of the default's speed) show some poses
// on two frames in a row.
constexpr int kUnevenSubsteps = 4;

// For each output frame, the frame of a script of source_frames frames shown there: starts at
// 0, ends at source_frames - 1, never decreases. Deterministic for (seed, name); the output
// length is lround(default_frames * L) (at least 2). Throws std::invalid_argument for
// default_frames < 2 or source_frames < 2.
std::vector<int> UnevenSourceFrames(uint32_t seed, const std::string& name, int default_frames,
                                    int source_frames);

// The script shown at the given frames of `inner` (each in [0, inner.frame_count)): the same
// name, description, categories and target; frame_count = source_frames.size().
SequenceScript Retimed(SequenceScript inner, std::vector<int> source_frames);

}  // namespace rgbdbench::synth
