// The "brisk" suite's promise (harness/synth/Suite.h): the default suite's sequences, the same
// scenes, with every motion played kBriskTempo times faster in proportionally fewer frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "harness/synth/Suite.h"

namespace rgbdbench::synth {
namespace {

// ball_handheld's camera shakes per frame (the same shake in both suites), so for it only the
// target's pose in the world follows the elapsed fraction; elsewhere its pose in the camera.
Eigen::Isometry3d TargetPose(const SequenceScript& script, int frame) {
    const FrameScene scene = script.frame_at(frame);
    if (script.name != "ball_handheld") return TargetCameraFromObject(scene);
    for (const SceneObject& object : scene.objects)
        if (object.id == kTargetId) return object.world_from_object;
    ADD_FAILURE() << "no target in " << script.name << " frame " << frame;
    return {};
}

void ExpectSamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                    const std::string& what) {
    EXPECT_LT((a.translation() - b.translation()).norm(), 1e-9) << what;
    EXPECT_LT((a.linear() - b.linear()).norm(), 1e-9) << what;
}

TEST(BriskSuite, SameSequencesInProportionallyFewerFrames) {
    const std::vector<SequenceScript> normal = MakeSuite("default", 3);
    const std::vector<SequenceScript> brisk = MakeSuite("brisk", 3);
    ASSERT_EQ(brisk.size(), normal.size());
    int total = 0;
    for (const SequenceScript& b : brisk) total += b.frame_count;
    EXPECT_EQ(total, 1629);  // docs/benchmark.md (the default suite: 2600)
    for (size_t k = 0; k < brisk.size(); ++k) {
        EXPECT_EQ(brisk[k].name, normal[k].name);
        EXPECT_EQ(brisk[k].categories, normal[k].categories);
        EXPECT_EQ(brisk[k].frame_count, std::lround(normal[k].frame_count / kBriskTempo))
            << brisk[k].name;
        EXPECT_LT(brisk[k].frame_count, normal[k].frame_count) << brisk[k].name;
    }
}

TEST(BriskSuite, TheSameMotionFromTheSameFirstToTheSameLastPose) {
    const std::vector<SequenceScript> normal = MakeSuite("default", 2);
    const std::vector<SequenceScript> brisk = MakeSuite("brisk", 2);
    for (size_t k = 0; k < brisk.size(); ++k) {
        const SequenceScript& b = brisk[k];
        const SequenceScript& d = normal[k];
        if (b.name == "ball_fast") {
            // Its motion is set per frame: the brisk sequence is the default's opening.
            for (int i = 0; i < b.frame_count; ++i)
                ExpectSamePose(TargetPose(b, i), TargetPose(d, i), b.name);
            continue;
        }
        ExpectSamePose(TargetPose(b, 0), TargetPose(d, 0), b.name + ", first frame");
        ExpectSamePose(TargetPose(b, b.frame_count - 1), TargetPose(d, d.frame_count - 1),
                       b.name + ", last frame");
        // Every brisk frame lies on the default motion at the same elapsed fraction: within
        // one default step (and a millimetre, for the turning points) of the default frames
        // either side of that fraction.
        for (int i = 1; i + 1 < b.frame_count; ++i) {
            const double at = static_cast<double>(i) * (d.frame_count - 1) / (b.frame_count - 1);
            const Eigen::Isometry3d p = TargetPose(b, i);
            const Eigen::Isometry3d lo = TargetPose(d, static_cast<int>(std::floor(at)));
            const Eigen::Isometry3d hi = TargetPose(d, static_cast<int>(std::ceil(at)));
            const auto moved = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& c) {
                return (a.translation() - c.translation()).norm();
            };
            const auto turned = [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& c) {
                return Eigen::AngleAxisd(a.linear().transpose() * c.linear()).angle();
            };
            EXPECT_LE(std::min(moved(p, lo), moved(p, hi)), moved(lo, hi) + 1e-3)
                << b.name << ", frame " << i;
            // And its rotation (a turning book barely moves): within one default step's turn,
            // and a tenth of a degree for the turning points.
            EXPECT_LE(std::min(turned(p, lo), turned(p, hi)), turned(lo, hi) + 2e-3)
                << b.name << ", frame " << i;
        }
    }
}

TEST(BriskSuite, IsListedAmongTheSuites) {
    const std::vector<std::string> names = SuiteNames();
    EXPECT_NE(std::find(names.begin(), names.end(), "brisk"), names.end());
}

}  // namespace
}  // namespace rgbdbench::synth
