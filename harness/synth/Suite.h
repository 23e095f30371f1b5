// The rendered benchmark's sequences as scripts: for every frame, the scene in front of the
// camera. A suite ("default", "brisk", "uneven", "smoke") is a list of scripts built from a seed;
// rendering and writing them is SynthesizeSuite's job (SuiteWriter.h).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "harness/synth/Scene.h"

namespace rgbdbench::synth {

constexpr uint8_t kTargetId = 1;
// How much faster the "brisk" suite plays the default suite's motions.
constexpr double kBriskTempo = 1.6;
static_assert(kBriskTempo >= 1,
              "brisk plays the default suite faster: every script keeps >= 2 frames");

// Invariant: frame_count >= 1; frame_at(i) for 0 <= i < frame_count contains exactly one object
// with id kTargetId whose mesh is target_mesh.
struct SequenceScript {
    std::string name;
    std::string tests;                    // what the sequence exercises, one line
    std::vector<std::string> categories;  // PTB categories: rigid, large/small, slow/fast, ...
    int frame_count = 0;
    MeshPtr target_mesh;
    std::function<FrameScene(int frame)> frame_at;
};

// "default" (17 sequences of 100-360 frames at 640x480: 12 short ones and the 5 of
// RevisitSequences.h), "brisk" (the default suite's sequences, same names, scenes and textures,
// every motion played kBriskTempo times faster in proportionally fewer frames; ball_fast, whose
// motion is set per frame, is only shorter; ball_handheld's camera shake stays per frame),
// "uneven" (the default suite's sequences, same names, scenes and textures, each motion along
// the same path at a seeded speed that changes within the sequence and over 0.7-1.2 times the
// default's frames, Tempo.h; ball_fast is the default's) and "smoke" (3 short 320x240
// sequences).
std::vector<std::string> SuiteNames();

// Deterministic for (suite, seed): textures and scene layout draw from generators seeded by the
// seed and the sequence name. Throws harness::Error for an unknown suite (listing the known).
std::vector<SequenceScript> MakeSuite(const std::string& suite, uint32_t seed);

// The target's pose in the camera frame at a frame of a script (what poses.txt stores).
Eigen::Isometry3d TargetCameraFromObject(const FrameScene& scene);

}  // namespace rgbdbench::synth
