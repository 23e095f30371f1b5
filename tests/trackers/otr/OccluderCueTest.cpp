// The occluder cue on depth maps with a known layout.
#include "core/OccluderCue.h"

#include <gtest/gtest.h>

#include <utility>

namespace rgbdbench::otr {
namespace {

// 200x120 depth map: background at 3000 mm, the target's box (60, 30, 40 x 60) at target_mm.
const cv::Rect2f kBox(60, 30, 40, 60);
cv::Mat Scene(double target_mm) {
    cv::Mat d(120, 200, CV_16UC1, cv::Scalar(3000));
    d(cv::Rect(kBox)).setTo(target_mm);
    return d;
}

TEST(OccluderCue, MeasuresTheShareOfTheBoxInFrontOfTheTarget) {
    OccluderCue cue;
    cv::Mat depth = Scene(1200);
    cue.Reset(depth, kBox);
    ASSERT_TRUE(cue.ReferenceMm().has_value());
    EXPECT_FLOAT_EQ(*cue.ReferenceMm(), 1200.0f);
    EXPECT_FLOAT_EQ(cue.Measure(depth, kBox), 0.0f);
    // The left quarter and then the left half covered by something at 700 mm.
    depth(cv::Rect(60, 30, 10, 60)).setTo(700);
    EXPECT_FLOAT_EQ(cue.Measure(depth, kBox), 0.25f);
    depth(cv::Rect(60, 30, 20, 60)).setTo(700);
    EXPECT_FLOAT_EQ(cue.Measure(depth, kBox), 0.5f);
    // Within the margin (the target's own relief), behind it, or missing: not in front.
    for (const int mm : {1050, 3000, 0}) {
        depth(cv::Rect(60, 30, 20, 60)).setTo(mm);
        EXPECT_FLOAT_EQ(cue.Measure(depth, kBox), 0.0f) << mm << " mm";
    }
    EXPECT_FLOAT_EQ(cue.Measure(cv::Mat(), kBox), 0.0f);  // no depth: no cue
}

TEST(OccluderCue, ATargetApproachingTheCameraIsNotItsOwnOccluder) {
    OccluderCue cue;
    cue.Reset(Scene(3000 - 1), kBox);
    // 60 mm nearer per frame for 30 frames (1.8 m/s at 30 fps), refreshed every frame.
    for (int k = 1; k <= 30; ++k) {
        const cv::Mat depth = Scene(3000 - 60.0 * k);
        EXPECT_FLOAT_EQ(cue.Measure(depth, kBox), 0.0f) << "frame " << k;
        cue.Advance(depth, kBox, true);
    }
    EXPECT_NEAR(*cue.ReferenceMm(), 1200.0f, 1.0f);
}

TEST(OccluderCue, BehindIsFartherThanTheReferenceByMoreThanTheMargin) {
    OccluderCue cue;  // margin 200 mm + 30 mm per stale frame
    EXPECT_FALSE(cue.Behind(Scene(3000), kBox)) << "no reference yet";
    cue.Reset(Scene(1200), kBox);
    EXPECT_TRUE(cue.Behind(Scene(3000), kBox)) << "the background";
    EXPECT_FALSE(cue.Behind(Scene(1350), kBox)) << "within the margin";
    EXPECT_FALSE(cue.Behind(Scene(1200), kBox));
    EXPECT_FALSE(cue.Behind(Scene(700), kBox)) << "nearer is the occluder's business";
    EXPECT_FALSE(cue.Behind(cv::Mat(), kBox)) << "no depth";
    EXPECT_FALSE(cue.Behind(Scene(0), kBox)) << "missing depth at the centre";
    // 1450 mm is 250 mm farther: behind when fresh, not after two stale frames (260 mm).
    EXPECT_TRUE(cue.Behind(Scene(1450), kBox));
    cue.Advance(Scene(1200), kBox, false);
    cue.Advance(Scene(1200), kBox, false);
    EXPECT_FALSE(cue.Behind(Scene(1450), kBox));
    // Only the box's centre is read: a target in front of far background is not behind.
    cv::Mat ring = Scene(3000);
    ring(cv::Rect(70, 45, 20, 30)).setTo(1200);
    EXPECT_FALSE(cue.Behind(ring, kBox));
}

// A thin target, a 6 px column at 1200 mm at kBox's left edge, over the background at 3000 mm,
// and its mask.
std::pair<cv::Mat, cv::Mat> ThinTarget() {
    cv::Mat depth = Scene(3000);
    depth(cv::Rect(61, 30, 6, 60)).setTo(1200);
    cv::Mat mask(depth.size(), CV_8U, cv::Scalar(0));
    mask(cv::Rect(61, 30, 6, 60)).setTo(255);
    return {depth, mask};
}

TEST(OccluderCue, WithAMaskBehindReadsTheTargetsPixelsNotTheBoxCentre) {
    OccluderCue cue;
    cue.Reset(Scene(1200), kBox);
    // The box's centre is background, the target's own pixels are not.
    const auto [thin, mask] = ThinTarget();
    EXPECT_TRUE(cue.Behind(thin, kBox)) << "by its centre, the box is on the background";
    EXPECT_FALSE(cue.Behind(thin, kBox, mask));
    // A box on the background whose segmentation fills it: behind by its pixels too.
    const cv::Mat background = Scene(3000);
    EXPECT_TRUE(cue.Behind(background, kBox, cv::Mat(background.size(), CV_8U, cv::Scalar(255))));
    // A mask without depth inside the box falls back to the centre.
    EXPECT_TRUE(cue.Behind(thin, kBox, cv::Mat(thin.size(), CV_8U, cv::Scalar(0))));
}

TEST(OccluderCue, AtTheReferenceDepthMeansWithinTheBaseMarginEitherWay) {
    OccluderCue cue;  // margin 200 mm
    EXPECT_FALSE(cue.AtReferenceDepth(Scene(1200), kBox)) << "no reference yet";
    cue.Reset(Scene(1200), kBox);
    EXPECT_TRUE(cue.AtReferenceDepth(Scene(1200), kBox));
    EXPECT_TRUE(cue.AtReferenceDepth(Scene(1390), kBox)) << "190 mm farther";
    EXPECT_TRUE(cue.AtReferenceDepth(Scene(1010), kBox)) << "190 mm nearer";
    EXPECT_FALSE(cue.AtReferenceDepth(Scene(1450), kBox));
    EXPECT_FALSE(cue.AtReferenceDepth(Scene(950), kBox));
    // The margin does not grow while the reference is stale (Behind's does).
    for (int k = 0; k < 10; ++k) cue.Advance(Scene(1450), kBox, false);
    EXPECT_FALSE(cue.AtReferenceDepth(Scene(1450), kBox));
    EXPECT_FALSE(cue.Behind(Scene(1450), kBox)) << "the grown margin admits it behind";
    // With a mask, the target's own pixels: a thin one at 1200 mm before the background.
    const auto [thin, mask] = ThinTarget();
    EXPECT_FALSE(cue.AtReferenceDepth(thin, kBox)) << "by its centre, the background";
    EXPECT_TRUE(cue.AtReferenceDepth(thin, kBox, mask));
    EXPECT_FALSE(cue.AtReferenceDepth(cv::Mat(), kBox)) << "no depth";
}

TEST(OccluderCue, WithinReachIsTheToleranceEitherWayOfTheFollowedDepth) {
    OccluderCue cue;
    EXPECT_TRUE(cue.WithinReach(Scene(500), kBox, cv::Mat(), 60, 10))
        << "no followed depth: can't tell";
    cue.Reset(Scene(1200), kBox);  // the followed depth starts as the reference
    EXPECT_TRUE(cue.WithinReach(Scene(1250), kBox, cv::Mat(), 60, 10)) << "50 mm farther";
    EXPECT_TRUE(cue.WithinReach(Scene(1140), kBox, cv::Mat(), 60, 10)) << "60 mm nearer";
    EXPECT_FALSE(cue.WithinReach(Scene(1270), kBox, cv::Mat(), 60, 10));
    EXPECT_FALSE(cue.WithinReach(Scene(1100), kBox, cv::Mat(), 60, 10)) << "a surface in front";
    // A target coming nearer by 30 mm per frame, tracked but never refreshed (a cue fires):
    // the followed depth goes along with it, 300 mm from the reference.
    for (int k = 1; k <= 10; ++k) {
        const cv::Mat place = Scene(1200 - 30 * k);
        ASSERT_TRUE(cue.WithinReach(place, kBox, cv::Mat(), 60, 10)) << k;
        cue.Follow(place, kBox, cv::Mat(), true, 60, 10);
    }
    EXPECT_FLOAT_EQ(*cue.ReferenceMm(), 1200.0f) << "not refreshed";
    EXPECT_TRUE(cue.WithinReach(Scene(870), kBox, cv::Mat(), 60, 10));
    EXPECT_FALSE(cue.WithinReach(Scene(1200), kBox, cv::Mat(), 60, 10)) << "where it was";
    // A step 120 mm nearer (a surface in front of it) is out of reach and is not followed; the
    // reach grows by 10 mm per frame on which it did not move, so after six such frames the
    // surface is within 60 + 6 * 10 mm.
    const cv::Mat occluder = Scene(780);
    EXPECT_FALSE(cue.WithinReach(occluder, kBox, cv::Mat(), 60, 10));
    for (int k = 1; k <= 5; ++k) {
        cue.Follow(occluder, kBox, cv::Mat(), true, 60, 10);
        ASSERT_FALSE(cue.WithinReach(occluder, kBox, cv::Mat(), 60, 10)) << k;
    }
    cue.Follow(occluder, kBox, cv::Mat(), false, 60, 10);  // not tracked: never followed
    EXPECT_TRUE(cue.WithinReach(occluder, kBox, cv::Mat(), 60, 10)) << "the reach grew to it";
    EXPECT_FALSE(cue.WithinReach(occluder, kBox, cv::Mat(), 60, 0))
        << "the followed depth is still 900 mm: the untracked frame did not move it";
    // A refresh sets it with the reference, and the reach starts again from the tolerance.
    cue.Advance(Scene(1000), kBox, true);
    EXPECT_TRUE(cue.WithinReach(Scene(1050), kBox, cv::Mat(), 60, 10));
    EXPECT_FALSE(cue.WithinReach(Scene(930), kBox, cv::Mat(), 60, 10)) << "70 mm: no growth left";
    // Without depth at Reset there is no followed depth, and Follow does not start one.
    OccluderCue blind;
    blind.Reset(cv::Mat(), kBox);
    blind.Follow(Scene(1200), kBox, cv::Mat(), true, 60, 10);
    EXPECT_TRUE(blind.WithinReach(Scene(500), kBox, cv::Mat(), 60, 10)) << "only a refresh does";
    // With a mask, the target's own pixels; without depth there, it cannot tell.
    const auto [thin, mask] = ThinTarget();  // the target at 1200 mm
    cue.Advance(thin, kBox, true, mask);
    EXPECT_FALSE(cue.WithinReach(thin, kBox, cv::Mat(), 60, 0)) << "by its centre, the background";
    EXPECT_TRUE(cue.WithinReach(thin, kBox, mask, 60, 0));
    EXPECT_TRUE(cue.WithinReach(cv::Mat(), kBox, cv::Mat(), 60, 0)) << "no depth";
}

TEST(OccluderCue, TheMarginGrowsWhileTheReferenceIsStale) {
    OccluderCue cue;  // margin 200 mm + 30 mm per stale frame
    cue.Reset(Scene(1200), kBox);
    cv::Mat depth = Scene(1200);
    depth(cv::Rect(kBox)).setTo(800);  // 400 mm nearer: in front
    for (int k = 0; k < 6; ++k) {
        EXPECT_FLOAT_EQ(cue.Measure(depth, kBox), 1.0f) << k << " stale frames";
        cue.Advance(depth, kBox, false);  // covered: no refresh
    }
    EXPECT_EQ(cue.StaleFrames(), 6);
    // 200 + 7 * 30 = 410 mm > 400 mm: the target may have come this near meanwhile.
    cue.Advance(depth, kBox, false);
    EXPECT_FLOAT_EQ(cue.Measure(depth, kBox), 0.0f);
    // A refresh takes the reference from the box's centre and restarts the margin.
    cue.Advance(depth, kBox, true);
    EXPECT_FLOAT_EQ(*cue.ReferenceMm(), 800.0f);
    EXPECT_EQ(cue.StaleFrames(), 0);
}

TEST(OccluderCue, ZeroIsMissingDepthEvenWithoutAMinimumDepth) {
    OccluderOptions no_minimum;
    no_minimum.min_depth_mm = 0;  // depth_min_mm may be 0
    OccluderCue cue(no_minimum);
    cv::Mat depth = Scene(1200);
    depth(cv::Rect(60, 30, 30, 60)).setTo(0);  // a hole in three quarters of the box
    cv::Mat mask = cv::Mat::zeros(depth.size(), CV_8U);
    mask(cv::Rect(kBox)).setTo(1);
    cue.Reset(depth, kBox);
    cue.Advance(depth, kBox, true, mask);
    EXPECT_FLOAT_EQ(*cue.ReferenceMm(), 1200.0f);
    EXPECT_FLOAT_EQ(cue.Measure(depth, kBox), 0.0f);
}

TEST(OccluderCue, TheReferenceComesFromTheBoxCentre) {
    // A cup-like target filling only the middle of its box: the box's corners see the wall.
    cv::Mat depth(120, 200, CV_16UC1, cv::Scalar(3000));
    depth(cv::Rect(70, 45, 20, 30)).setTo(1500);
    OccluderCue cue;
    cue.Reset(depth, kBox);
    EXPECT_FLOAT_EQ(*cue.ReferenceMm(), 1500.0f);
    OccluderCue without_depth;
    without_depth.Reset(cv::Mat(120, 200, CV_16UC1, cv::Scalar(0)), kBox);
    EXPECT_FALSE(without_depth.ReferenceMm().has_value());
    EXPECT_FLOAT_EQ(without_depth.Measure(depth, kBox), 0.0f);
    EXPECT_THROW(OccluderCue(OccluderOptions{200, 30, 0.0f, 100}), std::invalid_argument);
}

}  // namespace
}  // namespace rgbdbench::otr
