// The "brisk" suite's promise (harness/synth/Suite.h): the default suite's sequences, the same
// scenes, with every motion played kBriskTempo times faster in proportionally fewer frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "DefaultPath.h"
#include "harness/synth/Suite.h"

namespace rgbdbench::synth {
namespace {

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
        // Every brisk frame lies on the default motion at the same elapsed fraction.
        for (int i = 1; i + 1 < b.frame_count; ++i) {
            const double at = static_cast<double>(i) * (d.frame_count - 1) / (b.frame_count - 1);
            ExpectOnDefaultPath(TargetPose(b, i), d, at, b.name + ", frame " + std::to_string(i));
        }
    }
}

TEST(BriskSuite, IsListedAmongTheSuites) {
    const std::vector<std::string> names = SuiteNames();
    EXPECT_NE(std::find(names.begin(), names.end(), "brisk"), names.end());
}

}  // namespace
}  // namespace rgbdbench::synth
