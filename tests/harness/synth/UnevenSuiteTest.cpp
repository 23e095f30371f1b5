// The "uneven" suite's promise (harness/synth/Suite.h, Tempo.h): the default suite's sequences,
// the same scenes, each motion along the same path from the same first to the same last pose,
// at a seeded speed that changes within the sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "DefaultPath.h"
#include "harness/synth/Suite.h"
#include "harness/synth/Tempo.h"

namespace rgbdbench::synth {
namespace {

// A stretch's speed, in source frames per output frame, measured over its middle half (away
// from the rounding at its ends).
std::vector<double> StretchSpeeds(const std::vector<int>& source) {
    std::vector<double> speeds;
    const double n = static_cast<double>(source.size() - 1);
    for (int k = 0; k < kUnevenSegments; ++k) {
        const int a = static_cast<int>(std::ceil(n * (k + 0.25) / kUnevenSegments));
        const int b = static_cast<int>(std::floor(n * (k + 0.75) / kUnevenSegments));
        if (b > a) speeds.push_back(static_cast<double>(source[b] - source[a]) / (b - a));
    }
    return speeds;
}

TEST(UnevenTempo, StartsAtTheFirstFrameEndsAtTheLastAndNeverGoesBack) {
    for (const int frames : {2, 3, 100, 360}) {
        const int source_frames = kUnevenSubsteps * frames;
        const std::vector<int> f = UnevenSourceFrames(5, "seq", frames, source_frames);
        ASSERT_GE(f.size(), 2u);
        EXPECT_EQ(f.front(), 0);
        EXPECT_EQ(f.back(), source_frames - 1);
        EXPECT_TRUE(std::is_sorted(f.begin(), f.end())) << frames;
        EXPECT_GE(static_cast<double>(f.size()), std::floor(kUnevenShortest * frames)) << frames;
        EXPECT_LE(static_cast<double>(f.size()), std::ceil(kUnevenLongest * frames)) << frames;
    }
    EXPECT_THROW(UnevenSourceFrames(1, "seq", 1, 8), std::invalid_argument);
    EXPECT_THROW(UnevenSourceFrames(1, "seq", 8, 1), std::invalid_argument);
}

TEST(UnevenTempo, TheSpeedChangesWithinASequenceAndBetweenSeedsAndNames) {
    const std::vector<int> a = UnevenSourceFrames(1, "book_turn", 120, 480);
    EXPECT_EQ(a, UnevenSourceFrames(1, "book_turn", 120, 480));  // deterministic
    EXPECT_NE(a, UnevenSourceFrames(2, "book_turn", 120, 480));
    EXPECT_NE(a, UnevenSourceFrames(1, "box_easy", 120, 480));
    // Over many sequences: every stretch's speed, over the mean speed, lies between what the
    // drawn range allows (one stretch at the slowest and five at the fastest, and the
    // reverse), and a typical sequence's fastest stretch is more than twice its slowest.
    const double k = kUnevenSegments, lo = kUnevenSlowest, hi = kUnevenFastest;
    const double least = k * lo / (lo + (k - 1) * hi), most = k * hi / (hi + (k - 1) * lo);
    std::vector<double> ratios;
    for (uint32_t seed = 1; seed <= 40; ++seed) {
        const std::vector<int> f = UnevenSourceFrames(seed, "seq", 300, 1200);
        const double mean = 1199.0 / static_cast<double>(f.size() - 1);
        const std::vector<double> v = StretchSpeeds(f);
        ASSERT_EQ(v.size(), static_cast<size_t>(kUnevenSegments));
        for (double s : v) {  // 5% for the rounding to whole frames
            EXPECT_GE(s / mean, least * 0.95) << seed;
            EXPECT_LE(s / mean, most * 1.05) << seed;
        }
        ratios.push_back(*std::max_element(v.begin(), v.end()) /
                         *std::min_element(v.begin(), v.end()));
    }
    std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
    EXPECT_GT(ratios[ratios.size() / 2], 2.0);
}

TEST(UnevenSuite, TheDefaultSequencesWithTheirOwnLengths) {
    const std::vector<SequenceScript> normal = MakeSuite("default", 3);
    const std::vector<SequenceScript> uneven = MakeSuite("uneven", 3);
    ASSERT_EQ(uneven.size(), normal.size());
    int differ = 0;
    for (size_t k = 0; k < uneven.size(); ++k) {
        const SequenceScript& u = uneven[k];
        const SequenceScript& d = normal[k];
        EXPECT_EQ(u.name, d.name);
        EXPECT_EQ(u.categories, d.categories);
        EXPECT_EQ(u.tests, d.tests);
        EXPECT_GE(u.frame_count, std::floor(kUnevenShortest * d.frame_count)) << u.name;
        EXPECT_LE(u.frame_count, std::ceil(kUnevenLongest * d.frame_count)) << u.name;
        if (u.name == "ball_fast") {
            EXPECT_EQ(u.frame_count, d.frame_count);
        }
        differ += u.frame_count != d.frame_count;
    }
    EXPECT_GE(differ, 12);
}

TEST(UnevenSuite, TheSameMotionFromTheSameFirstToTheSameLastPose) {
    const uint32_t seed = 2;
    const std::vector<SequenceScript> normal = MakeSuite("default", seed);
    const std::vector<SequenceScript> uneven = MakeSuite("uneven", seed);
    for (size_t k = 0; k < uneven.size(); ++k) {
        const SequenceScript& u = uneven[k];
        const SequenceScript& d = normal[k];
        if (u.name == "ball_fast") {
            // Its motion is set per frame: the default sequence itself.
            for (int i = 0; i < u.frame_count; ++i)
                ExpectSamePose(TargetPose(u, i), TargetPose(d, i), u.name);
            continue;
        }
        ExpectSamePose(TargetPose(u, 0), TargetPose(d, 0), u.name + ", first frame");
        ExpectSamePose(TargetPose(u, u.frame_count - 1), TargetPose(d, d.frame_count - 1),
                       u.name + ", last frame");
        // Every frame lies on the default motion where its tempo puts it: the inner script is
        // kUnevenSubsteps times finer, so source frame f is default frame f (N - 1) / (4N - 1).
        const int fine = kUnevenSubsteps * d.frame_count;
        const std::vector<int> source = UnevenSourceFrames(seed, u.name, d.frame_count, fine);
        ASSERT_EQ(static_cast<int>(source.size()), u.frame_count) << u.name;
        for (int i = 1; i + 1 < u.frame_count; ++i) {
            const double at = static_cast<double>(source[static_cast<size_t>(i)]) *
                              (d.frame_count - 1) / (fine - 1);
            ExpectOnDefaultPath(TargetPose(u, i), d, at, u.name + ", frame " + std::to_string(i));
        }
    }
}

TEST(UnevenSuite, IsListedAmongTheSuites) {
    const std::vector<std::string> names = SuiteNames();
    EXPECT_NE(std::find(names.begin(), names.end(), "uneven"), names.end());
}

}  // namespace
}  // namespace rgbdbench::synth
