// Checks shared by the tests of suites that replay the default suite's motions at another tempo
// ("brisk", "uneven"; harness/synth/Suite.h): a frame's target pose, and whether it lies on the
// default motion at a given elapsed point.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "harness/synth/Suite.h"

namespace rgbdbench::synth {

// ball_handheld's camera shakes per frame (not along the motion), so for it only the target's
// pose in the world follows the elapsed fraction; elsewhere its pose in the camera.
inline Eigen::Isometry3d TargetPose(const SequenceScript& script, int frame) {
    const FrameScene scene = script.frame_at(frame);
    if (script.name != "ball_handheld") return TargetCameraFromObject(scene);
    for (const SceneObject& object : scene.objects)
        if (object.id == kTargetId) return object.world_from_object;
    ADD_FAILURE() << "no target in " << script.name << " frame " << frame;
    return {};
}

inline void ExpectSamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                           const std::string& what) {
    EXPECT_LT((a.translation() - b.translation()).norm(), 1e-9) << what;
    EXPECT_LT((a.linear() - b.linear()).norm(), 1e-9) << what;
}

// The pose p lies on the default script d's motion at fractional frame `at`: within one default
// step (and a millimetre, for the turning points) of the default frames either side of it, and
// within one step's turn (and a tenth of a degree) in rotation, since a turning book barely
// moves.
inline void ExpectOnDefaultPath(const Eigen::Isometry3d& p, const SequenceScript& d, double at,
                                const std::string& what) {
    const Eigen::Isometry3d lo = TargetPose(d, static_cast<int>(std::floor(at)));
    const Eigen::Isometry3d hi = TargetPose(d, static_cast<int>(std::ceil(at)));
    const auto moved = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& c) {
        return (a.translation() - c.translation()).norm();
    };
    const auto turned = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& c) {
        return Eigen::AngleAxisd(a.linear().transpose() * c.linear()).angle();
    };
    EXPECT_LE(std::min(moved(p, lo), moved(p, hi)), moved(lo, hi) + 1e-3) << what;
    EXPECT_LE(std::min(turned(p, lo), turned(p, hi)), turned(lo, hi) + 2e-3) << what;
}

}  // namespace rgbdbench::synth
