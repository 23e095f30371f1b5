// The model as a learning mask: drawn where the frame's depth agrees with it, and the two
// quality signals (depth agreement, agreement with the segmentation) that decide whether the
// tracker learns from it, computed without ground truth.
#include "preimage/ModelProjection.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "RenderedObject.h"
#include "preimage/Preimage.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;

// Every surfel drawn, whatever its confidence (a model straight from Init).
ProjectionOptions AllSurfels(float depth_tolerance_m) {
    ProjectionOptions o;
    o.min_confidence = 0;
    o.depth_tolerance_m = depth_tolerance_m;
    return o;
}

class ModelProjectionTest : public ::testing::Test {
protected:
    void SetUp() override {
        pose_ = PoseAt(0, 0, 1.0f, 30, 20);
        view_ = Render(TexturedBox(), pose_);
        ASSERT_TRUE(preimage_.Init(view_.rgb, view_.depth_mm, Camera(), view_.mask, 0));
    }
    ProjectedMask Project(const cv::Mat& depth_mm, float tolerance_m) const {
        const SurfelModel& model = preimage_.Model();
        return ProjectModel(model, model.camera_from_object, Camera(), ImageSize(),
                            AllSurfels(tolerance_m), depth_mm);
    }

    Eigen::Isometry3f pose_;
    RenderedView view_;
    Preimage preimage_;
};

TEST_F(ModelProjectionTest, AtTheTruePoseEverySurfelAgreesWithTheDepth) {
    const ProjectedMask m = Project(view_.depth_mm, 0.03f);
    EXPECT_GT(m.depth_agreement, 0.98f);
    EXPECT_EQ(m.agreeing + m.contradicted, static_cast<int>(preimage_.Model().surfels.size()));
    EXPECT_GT(MaskIou(m.mask, view_.mask), 0.85);
}

// The object moved 10 cm back while the model stayed: its surfels hang in front of the
// measured surface, and none of them is drawn; without the test all of them are.
TEST_F(ModelProjectionTest, SurfelsTheDepthContradictsAreLeftOut) {
    const RenderedView moved = Render(TexturedBox(), PoseAt(0, 0, 1.1f, 30, 20));
    const ProjectedMask carved = Project(moved.depth_mm, 0.03f);
    EXPECT_LT(carved.depth_agreement, 0.05f);
    EXPECT_LT(carved.area_px, cv::countNonZero(view_.mask) / 10);
    const ProjectedMask all = Project(moved.depth_mm, 0.0f);
    EXPECT_EQ(all.agreeing + all.contradicted, 0);
    EXPECT_FLOAT_EQ(all.depth_agreement, 1.0f);
    EXPECT_GT(MaskIou(all.mask, view_.mask), 0.85);
    // No depth: nothing to test against.
    EXPECT_GT(MaskIou(Project(cv::Mat(), 0.03f).mask, view_.mask), 0.85);
}

// The dilation alone grows the outline by half its element: a small target's projection is much
// larger than the target. The closing keeps the outline and still fills the gaps between surfel
// centres when a model fused far away is seen from twice nearer.
TEST(ModelProjection, TheClosingKeepsASmallTargetsOutlineAndFillsTheGaps) {
    const Eigen::Isometry3f far = PoseAt(0, 0, 1.6f, 0, 0);
    const RenderedView ball = Render(TexturedSphere(0.04f), far);
    Preimage preimage;
    ASSERT_TRUE(preimage.Init(ball.rgb, ball.depth_mm, Camera(), ball.mask, 0));
    const SurfelModel& model = preimage.Model();
    const Eigen::Isometry3f object_from_camera = far.inverse();
    // The model's pose for a camera pose of the object (the model's frame is its own).
    const auto at = [&](const Eigen::Isometry3f& pose) {
        return Eigen::Isometry3f(pose * object_from_camera * model.camera_from_object);
    };
    ProjectionOptions dilated = AllSurfels(0), closed = AllSurfels(0);
    closed.closing = true;
    const int area = cv::countNonZero(ball.mask);
    const ProjectedMask grown = ProjectModel(model, at(far), Camera(), ImageSize(), dilated);
    const ProjectedMask kept = ProjectModel(model, at(far), Camera(), ImageSize(), closed);
    EXPECT_GT(grown.area_px, 1.3 * area);
    EXPECT_LT(kept.area_px, 1.1 * area);
    EXPECT_GT(MaskIou(kept.mask, ball.mask), MaskIou(grown.mask, ball.mask) + 0.1);
    EXPECT_GT(MaskIou(kept.mask, ball.mask), 0.85);
    // Twice nearer: the surfel centres are about 2 px apart, and the closing still gives one
    // solid mask of the nearer ball.
    const Eigen::Isometry3f near = PoseAt(0, 0, 0.8f, 0, 0);
    const RenderedView near_ball = Render(TexturedSphere(0.04f), near);
    ProjectionOptions points = AllSurfels(0);
    points.dilation_px = 1;
    const ProjectedMask sparse = ProjectModel(model, at(near), Camera(), ImageSize(), points);
    const ProjectedMask solid = ProjectModel(model, at(near), Camera(), ImageSize(), closed);
    EXPECT_LT(MaskIou(sparse.mask, near_ball.mask), 0.5);
    EXPECT_GT(MaskIou(solid.mask, near_ball.mask), 0.85);
}

TEST(SegmentationAgreement, IsTheIouInsideTheSegmentationsBox) {
    cv::Mat seg = cv::Mat::zeros(100, 100, CV_8U), proj = cv::Mat::zeros(100, 100, CV_8U);
    seg(cv::Rect(10, 10, 20, 20)).setTo(255);
    proj(cv::Rect(20, 10, 20, 20)).setTo(255);  // half inside the segmentation's box
    EXPECT_FLOAT_EQ(SegmentationAgreement(proj, seg), 200.0f / 400.0f);
    proj(cv::Rect(60, 60, 30, 30)).setTo(1);  // outside the box: not learnt from, not counted
    EXPECT_FLOAT_EQ(SegmentationAgreement(proj, seg), 0.5f);
    EXPECT_FLOAT_EQ(SegmentationAgreement(seg, seg), 1.0f);
    EXPECT_FLOAT_EQ(SegmentationAgreement(proj, cv::Mat::zeros(100, 100, CV_8U)), 0.0f);
    EXPECT_FLOAT_EQ(SegmentationAgreement(cv::Mat(), seg), 0.0f);
}

// The tracker learns from the projection only when it agrees with the segmentation enough.
TEST(Preimage, TheSegmentationAgreementThresholdDecidesWhetherTheMaskIsUsable) {
    const RenderedView first = Render(TexturedBox(), PoseAt(0, 0, 1.0f, 30, 20));
    const RenderedView next = Render(TexturedBox(), PoseAt(0.01f, 0, 1.0f, 32, 20));
    const cv::Moments m = cv::moments(next.mask, true);
    const cv::Point2f centre(static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00));
    float agreement = 0;
    for (const float threshold : {0.0f, 0.5f, 0.999f}) {
        PreimageOptions options;
        options.min_segmentation_agreement = threshold;
        Preimage preimage(options);
        ASSERT_TRUE(preimage.Init(first.rgb, first.depth_mm, Camera(), first.mask, 0));
        const PreimageStep step =
            preimage.Track(next.rgb, next.depth_mm, Camera(), next.mask, centre, 1);
        ASSERT_TRUE(step.fitted);
        EXPECT_FLOAT_EQ(step.segmentation_agreement,
                        SegmentationAgreement(step.projection.mask, next.mask));
        agreement = step.segmentation_agreement;
        EXPECT_EQ(step.mask_usable, agreement >= threshold) << threshold;
    }
    // The dilated projection of a well-fitted model: close to the true mask, not equal.
    EXPECT_GT(agreement, 0.6f);
    EXPECT_LT(agreement, 0.999f);
}

TEST_F(ModelProjectionTest, TheDrawnSurfelsMeanConfidenceIsReported) {
    // Straight from Init every surfel has the stable confidence and all of them are drawn.
    const ProjectedMask m = Project(view_.depth_mm, 0.0f);
    EXPECT_EQ(m.drawn, static_cast<int>(preimage_.Model().surfels.size()));
    EXPECT_FLOAT_EQ(m.mean_confidence, FusionOptions{}.stable_confidence);
}

TEST(NextConfidenceThreshold, RisesToTheImageAverageAndNeverFallsOrPassesTheCap) {
    // Co-Fusion's min(max(threshold, avg), cap), avg = the mask's share of the image x the
    // drawn surfels' mean confidence.
    ProjectionOptions o;
    ProjectedMask p;
    p.area_px = 3072;  // 1% of 640 x 480
    p.mean_confidence = 40.0f;
    const double image = 640.0 * 480.0;
    EXPECT_FLOAT_EQ(NextConfidenceThreshold(0.01f, p, image, o), 0.4f);
    EXPECT_FLOAT_EQ(NextConfidenceThreshold(0.5f, p, image, o), 0.5f) << "never falls";
    p.mean_confidence = 4000.0f;
    EXPECT_FLOAT_EQ(NextConfidenceThreshold(0.5f, p, image, o), 9.0f) << "the cap";
    EXPECT_FLOAT_EQ(NextConfidenceThreshold(0.5f, ProjectedMask{}, image, o), 0.5f);
}

TEST(Preimage, TheAdaptiveThresholdStartsLowAndFollowsTheRule) {
    PreimageOptions options;
    options.projection.adaptive_confidence = true;
    Preimage preimage(options);
    RenderedView view = Render(TexturedBox(), PoseAt(0, 0, 1.0f, 30, 20));
    ASSERT_TRUE(preimage.Init(view.rgb, view.depth_mm, Camera(), view.mask, 0));
    EXPECT_FLOAT_EQ(preimage.ProjectionThreshold(), 0.01f);
    float threshold = preimage.ProjectionThreshold();
    for (int i = 1; i <= 6; ++i) {
        view = Render(TexturedBox(), PoseAt(0.005f * i, 0, 1.0f, 30 + 2 * i, 20));
        const cv::Moments m = cv::moments(view.mask, true);
        const cv::Point2f centre(static_cast<float>(m.m10 / m.m00),
                                 static_cast<float>(m.m01 / m.m00));
        const PreimageStep step =
            preimage.Track(view.rgb, view.depth_mm, Camera(), view.mask, centre, i);
        ASSERT_TRUE(step.fitted) << i;
        const float expected =
            NextConfidenceThreshold(threshold, step.projection,
                                    static_cast<double>(view.depth_mm.total()), options.projection);
        EXPECT_FLOAT_EQ(preimage.ProjectionThreshold(), expected) << i;
        EXPECT_GE(expected, threshold);
        threshold = expected;
    }
    EXPECT_GT(threshold, 0.01f) << "a fitted, growing model raises it";
    EXPECT_LT(threshold, FusionOptions{}.stable_confidence) << "below our fixed threshold";
}

}  // namespace
}  // namespace rgbdbench::preimage
