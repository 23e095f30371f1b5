// ICP on exactly rendered views, by every backend (ours with and without the photometric term,
// with and without the degenerate-direction rule, PCL's point-to-plane and GICP): a known 6-DoF
// motion is recovered; another object is rejected. A face seen head-on keeps the prediction
// (or moves to the weak prior) along itself under the degenerate-direction rule. A fit on a
// fragment of the model fails the coverage test.
#include "preimage/ProjectiveIcp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "RenderedObject.h"
#include "preimage/Preimage.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;

cv::Rect Around(const cv::Mat& mask, int margin) {
    const cv::Rect r = cv::boundingRect(mask);
    return {r.x - margin, r.y - margin, r.width + 2 * margin, r.height + 2 * margin};
}

// pose moved by 5 degrees about a skew axis through the object's centre and 2 cm sideways,
// backwards and down (the 2D tracker's prediction removes most translation in the tracker).
Eigen::Isometry3f Moved(const Eigen::Isometry3f& pose) {
    Eigen::Isometry3f turn = Eigen::Isometry3f::Identity();
    turn.linear() = Eigen::AngleAxisf(5.0f * static_cast<float>(M_PI) / 180.0f,
                                      Eigen::Vector3f(1.0f, 2.0f, 0.5f).normalized())
                        .toRotationMatrix();
    Eigen::Isometry3f moved = pose * turn;
    moved.translation() += Eigen::Vector3f(0.012f, 0.008f, 0.014f);
    return moved;
}

// The box's model made from its view at a, aligned by options' ICP to its view at b, starting
// from the model's pose at a.
struct Alignment {
    bool initialised = false;  // the model could be made from the view at a
    IcpResult result;
    Eigen::Isometry3f start, truth;  // the model's pose at a and at b
};

// weak_prior(start, truth), when given: the pose the rule's weak directions move to.
using WeakPrior = Eigen::Isometry3f (*)(const Eigen::Isometry3f&, const Eigen::Isometry3f&);

Alignment AlignBoxMotion(const Eigen::Isometry3f& a, const Eigen::Isometry3f& b,
                         const PreimageOptions& options, WeakPrior weak_prior = nullptr) {
    const auto box = TexturedBox();
    const RenderedView first = Render(box, a);
    Preimage preimage(options);
    Alignment out;
    out.initialised = preimage.Init(first.rgb, first.depth_mm, Camera(), first.mask, 0);
    if (!out.initialised) return out;
    // The model's object frame, seen from the mesh's.
    const Eigen::Isometry3f mesh_from_model = a.inverse() * preimage.Model().camera_from_object;
    const RenderedView second = Render(box, b);
    const FramePyramid frame = PreprocessDepth(second.depth_mm, second.rgb, second.mask, Camera(),
                                               Around(second.mask, 16), options.depth);
    out.start = preimage.Model().camera_from_object;
    out.truth = b * mesh_from_model;
    const Eigen::Isometry3f prior = weak_prior ? weak_prior(out.start, out.truth) : out.start;
    out.result =
        AlignModel(frame, preimage.Model(), out.start, options.icp, weak_prior ? &prior : nullptr);
    return out;
}

struct Backend {
    const char* name;
    IcpBackend backend;
    bool photometric;
    double degenerate_ratio;  // ours: IcpOptions::degenerate_eigenvalue_ratio
};

PreimageOptions OptionsFor(const Backend& b) {
    PreimageOptions options;
    options.icp.backend = b.backend;
    options.icp.use_photometric = b.photometric;
    options.icp.degenerate_eigenvalue_ratio = b.degenerate_ratio;
    options.icp.geometric_weight = b.photometric ? 100.0f : options.icp.geometric_weight;
    return options;
}

class ProjectiveIcpTest : public ::testing::TestWithParam<Backend> {};

TEST_P(ProjectiveIcpTest, RecoversAKnownMotionOfARenderedBox) {
    const Eigen::Isometry3f a = PoseAt(0.02f, -0.01f, 0.8f, 35, 25);
    const PreimageOptions options = OptionsFor(GetParam());
    const Alignment x = AlignBoxMotion(a, Moved(a), options);
    ASSERT_TRUE(x.initialised);
    ASSERT_GT(DistanceM(x.start, x.truth), 0.015f);  // the motion is not negligible
    const IcpResult& r = x.result;
    EXPECT_TRUE(r.passed);
    EXPECT_LT(DistanceM(r.camera_from_object, x.truth), 0.002f);
    EXPECT_LT(AngleDeg(r.camera_from_object, x.truth), 1.0f);
    EXPECT_LT(r.icp_error, options.icp.error_threshold);
    EXPECT_LT(r.rms_m, 0.002);
    EXPECT_GT(r.inliers, 1000);
}

TEST_P(ProjectiveIcpTest, RejectsAnotherObject) {
    const Eigen::Isometry3f a = PoseAt(0.02f, -0.01f, 0.8f, 35, 25);
    const RenderedView first = Render(TexturedBox(), a);
    const PreimageOptions options = OptionsFor(GetParam());
    Preimage preimage(options);
    ASSERT_TRUE(preimage.Init(first.rgb, first.depth_mm, Camera(), first.mask, 0));
    // A ball where the box was.
    const RenderedView other = Render(TexturedSphere(0.09f), a);
    const FramePyramid frame = PreprocessDepth(other.depth_mm, other.rgb, other.mask, Camera(),
                                               Around(other.mask, 16), options.depth);
    const IcpResult r =
        AlignModel(frame, preimage.Model(), preimage.Model().camera_from_object, options.icp);
    EXPECT_FALSE(r.passed);
    // GICP slides the ball onto a corner of the box with a small error over few inliers: the
    // inlier ratio rejects it there, the error itself for our ICP and PCL's point-to-plane.
    if (GetParam().backend != IcpBackend::kPclGicp) {
        EXPECT_GT(r.icp_error, options.icp.error_threshold);
    }
    EXPECT_GT(r.rms_m, 0.005);
    // Preimage::Track keeps the model as it was: no fusion of the wrong data.
    const size_t before = preimage.Model().surfels.size();
    const cv::Moments m = cv::moments(other.mask, true);
    const PreimageStep step = preimage.Track(other.rgb, other.depth_mm, Camera(), other.mask,
                                             cv::Point2f(m.m10 / m.m00, m.m01 / m.m00), 1);
    EXPECT_FALSE(step.fitted);
    EXPECT_FALSE(step.mask_usable);
    EXPECT_EQ(preimage.Model().surfels.size(), before);
}

// A face seen head-on is a plane: depth constrains its distance and its two tilts, not where it
// is along the plane nor how it turns about its normal. Those directions must keep the prediction
// (the 2D tracker's position, the previous rotation) rather than slide to wherever the solve of
// a near-singular system takes them; the directions depth does constrain are still recovered.
// A rotation of deg degrees about axis.
Eigen::Matrix3f Turned(float deg, const Eigen::Vector3f& axis) {
    return Eigen::AngleAxisf(deg * static_cast<float>(M_PI) / 180.0f, axis).toRotationMatrix();
}

// The box's front face head-on at 0.8 m (a), then the object 1 cm farther, tilted by 3 degrees
// about x, and 1.5 cm along its face (b).
struct HeadOnFaceMotion {
    Eigen::Isometry3f a = PoseAt(0.0f, 0.0f, 0.8f, 0, 0);
    Eigen::Isometry3f b = Moved();
    Eigen::Isometry3f Moved() const {
        Eigen::Isometry3f m = a;
        m.linear() = Turned(3.0f, Eigen::Vector3f::UnitX());
        m.translation() += Eigen::Vector3f(0.015f, 0.0f, 0.01f);
        return m;
    }
};

TEST(ProjectiveIcpDegenerateDirections, AFaceSeenHeadOnKeepsThePredictionAlongItself) {
    const HeadOnFaceMotion motion;
    PreimageOptions options;
    options.icp.degenerate_eigenvalue_ratio = 0.01;
    const Alignment x = AlignBoxMotion(motion.a, motion.b, options);
    ASSERT_TRUE(x.initialised);
    const Eigen::Vector3f t = x.result.camera_from_object.translation();
    // Depth and tilt: recovered (the model's origin is behind the face, so the tilt moves it).
    EXPECT_NEAR(t.z(), x.truth.translation().z(), 0.002f);
    EXPECT_LT(AngleDeg(x.result.camera_from_object, x.truth), 0.5f);
    // Along the face: the prediction, not the truth 1.5 cm away nor anywhere else.
    EXPECT_NEAR(t.x(), x.start.translation().x(), 0.002f);
    EXPECT_GT(std::abs(t.x() - x.truth.translation().x()), 0.01f);
}

// With a prior, the weak directions go to it instead: here a prior that has the true position
// along the face and a turn about the face's normal (and the start's depth and tilt, which the
// data corrects), at two ratios.
TEST(ProjectiveIcpDegenerateDirections, AFaceSeenHeadOnMovesToTheWeakPriorAlongItself) {
    const HeadOnFaceMotion motion;
    const WeakPrior along_the_face_at_the_truth_and_turned = [](const Eigen::Isometry3f& start,
                                                                const Eigen::Isometry3f& truth) {
        Eigen::Isometry3f prior = start;
        prior.translation().x() = truth.translation().x();
        prior.linear() = Turned(4.0f, Eigen::Vector3f::UnitZ()) * start.linear();
        return prior;
    };
    for (const double ratio : {0.001, 0.01}) {
        SCOPED_TRACE(ratio);
        PreimageOptions options;
        options.icp.degenerate_eigenvalue_ratio = ratio;
        const Alignment x =
            AlignBoxMotion(motion.a, motion.b, options, along_the_face_at_the_truth_and_turned);
        ASSERT_TRUE(x.initialised);
        const Eigen::Isometry3f& r = x.result.camera_from_object;
        EXPECT_TRUE(x.result.passed);
        // Depth: the data's. Along the face: the prior's, 1.5 cm from the start (x), and the
        // start's (y, which the prior keeps).
        EXPECT_NEAR(r.translation().z(), x.truth.translation().z(), 0.002f);
        EXPECT_NEAR(r.translation().x(), x.truth.translation().x(), 0.002f);
        EXPECT_NEAR(r.translation().y(), x.start.translation().y(), 0.002f);
        // Rotation: the data's tilt about x, the prior's 4 degrees about the normal (z).
        Eigen::Isometry3f expected = x.truth;
        expected.linear() = Turned(4.0f, Eigen::Vector3f::UnitZ()) * x.truth.linear();
        EXPECT_LT(AngleDeg(r, expected), 0.5f);
    }
}

// The data covers a fragment of where the model is drawn: a board flush with a part of the
// box's front face, near one corner, nothing else within reach (the wall is far behind). Every board point
// is an inlier of the model at its true pose, so the error and the inlier ratio pass; only the
// share of the model's pixels that found an inlier shows that the rest of the model has no
// support. That is the fit held on an occluder that covers the target (issue 16). The frame's
// crop here holds the whole model; Preimage::Track crops to the depth layer's box (grown by
// the bilateral filter's radius), so there the same board is judged within its own box: its
// coverage is 0.41-0.43 and it passes (docs/preimage.md, "The model's coverage").
TEST(ProjectiveIcpModelCoverage, AFragmentOfTheModelIsNoEvidenceOfItsPose) {
    const Eigen::Isometry3f a = PoseAt(0.02f, -0.01f, 0.8f, 35, 25);
    const RenderedView whole = Render(TexturedBox(), a);
    PreimageOptions options;
    options.icp.degenerate_eigenvalue_ratio = 0.001;  // (the default) it cannot slide off it
    Preimage preimage(options);
    ASSERT_TRUE(preimage.Init(whole.rgb, whole.depth_mm, Camera(), whole.mask, 0));
    const Eigen::Isometry3f& pose = preimage.Model().camera_from_object;
    // The board's front flush with the box's front face (object z = -0.05 m, the face towards
    // the camera), 8 x 6 cm near its (-x, +y) corner.
    Eigen::Isometry3f on_the_face = Eigen::Isometry3f::Identity();
    on_the_face.translation() = Eigen::Vector3f(-0.05f, 0.035f, -0.048f);
    const RenderedView fragment = Render(TexturedBoard(0.08f, 0.06f), a * on_the_face);
    const auto align = [&](const RenderedView& view, float min_coverage) {
        IcpOptions icp = options.icp;
        icp.min_model_coverage = min_coverage;
        const FramePyramid frame = PreprocessDepth(view.depth_mm, view.rgb, view.mask, Camera(),
                                                   Around(whole.mask, 16), options.depth);
        return AlignModel(frame, preimage.Model(), pose, icp);
    };
    const float at_default = IcpOptions{}.min_model_coverage;  // 0.4
    const IcpResult blind = align(fragment, 0);
    EXPECT_TRUE(blind.passed);  // without the coverage test: an exact fit
    EXPECT_GT(blind.inlier_ratio, 0.9f);
    EXPECT_LT(blind.model_coverage, 0.2f);
    EXPECT_FALSE(align(fragment, at_default).passed);
    // The whole box, and the box with its left 30 % unmeasured (an occluder nearer than the
    // depth layer reaches), pass the same test.
    const IcpResult full = align(whole, at_default);
    EXPECT_TRUE(full.passed);
    EXPECT_GT(full.model_coverage, 0.8f);
    EXPECT_LE(full.model_coverage, 1.0f);
    RenderedView occluded = whole;
    occluded.mask = whole.mask.clone();
    const cv::Rect r = cv::boundingRect(whole.mask);
    occluded.mask(cv::Rect(r.x, r.y, r.width * 3 / 10, r.height)).setTo(0);
    const IcpResult part = align(occluded, at_default);
    EXPECT_TRUE(part.passed);
    EXPECT_GT(part.model_coverage, 0.5f);
    EXPECT_LT(part.model_coverage, full.model_coverage);
}

// Through Preimage::Track, as the tracker runs it (its prediction, its crop): a ball, then a
// board across it 3 cm in front, that the segmentation takes for the target (the mask is the
// board where the ball was). Depth pulls the model onto the board with a small error, and the
// ball's surfels that agree with it (normals within 20 degrees of the board's) are a small cap:
// the coverage test alone fails the fit, as does the inlier ratio here.
TEST(ProjectiveIcpModelCoverage, ABallHeldOnABoardAcrossItFailsInTheTracker) {
    const Eigen::Isometry3f at = PoseAt(0.0f, 0.0f, 0.8f, 0, 0);
    const auto ball = TexturedSphere(0.09f);
    const RenderedView first = Render(ball, at);
    Eigen::Isometry3f in_front = at;
    in_front.translation().z() -= 0.09f + 0.03f;
    const RenderedView board = Render(TexturedBoard(0.4f, 0.4f), in_front);
    RenderedView occluded = board;
    occluded.mask = cv::Mat::zeros(board.mask.size(), CV_8U);
    occluded.mask(Around(first.mask, 0)).setTo(255);
    occluded.mask &= board.mask;
    const cv::Moments m = cv::moments(first.mask, true);
    const cv::Point2f centre(static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00));
    const auto track = [&](const RenderedView& view, float min_coverage, float min_ratio) {
        PreimageOptions options;
        options.icp.min_model_coverage = min_coverage;
        options.icp.min_inlier_ratio = min_ratio;
        Preimage preimage(options);
        EXPECT_TRUE(preimage.Init(first.rgb, first.depth_mm, Camera(), first.mask, 0));
        return preimage.Track(view.rgb, view.depth_mm, Camera(), view.mask, centre, 1);
    };
    const IcpOptions defaults;
    // Error and inlier count alone pass it.
    EXPECT_TRUE(track(occluded, 0, 0).fitted);
    const PreimageStep on_board = track(occluded, defaults.min_model_coverage, 0);
    EXPECT_FALSE(on_board.fitted);
    EXPECT_LT(on_board.icp.model_coverage, 0.25f);
    EXPECT_FALSE(track(occluded, defaults.min_model_coverage, defaults.min_inlier_ratio).fitted);
    // The ball itself, moved, passes with the defaults.
    const PreimageStep on_ball =
        track(Render(ball, Moved(at)), defaults.min_model_coverage, defaults.min_inlier_ratio);
    EXPECT_TRUE(on_ball.fitted);
    EXPECT_GT(on_ball.icp.model_coverage, 0.8f);
}

INSTANTIATE_TEST_SUITE_P(
    Backends, ProjectiveIcpTest,
    ::testing::Values(Backend{"GeometricPlainLdlt", IcpBackend::kProjective, false, 0.0},
                      // the default
                      Backend{"GeometricRuleAtAThousandth", IcpBackend::kProjective, false, 0.001},
                      // the rule judged rotations about the camera before 5c3d9e1, and this
                      // box's 5-degree turn was left undone
                      Backend{"GeometricDegenerateRule", IcpBackend::kProjective, false, 0.01},
                      Backend{"WithPhotometric", IcpBackend::kProjective, true, 0.0},
                      Backend{"PclPointToPlane", IcpBackend::kPclPointToPlane, false, 0.0},
                      Backend{"PclGicp", IcpBackend::kPclGicp, false, 0.0}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace rgbdbench::preimage
