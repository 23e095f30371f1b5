// Fusion on an exactly rendered turning box: the model grows over the newly seen faces, and
// projected at the true pose it reproduces the true mask.
#include "preimage/SurfelFusion.h"

#include <gtest/gtest.h>

#include <array>
#include <opencv2/imgproc.hpp>

#include "RenderedObject.h"
#include "preimage/ModelProjection.h"
#include "preimage/Preimage.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;

Eigen::Isometry3f Turning(int frame) {
    return PoseAt(0.0f, 0.0f, 0.8f, 20.0f + 3.0f * frame, 20.0f);
}

cv::Point2f Centroid(const cv::Mat& mask) {
    const cv::Moments m = cv::moments(mask, true);
    return {static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00)};
}

// Surfels whose normal (in the mesh frame) points along direction.
int SurfelsFacing(const SurfelModel& model, const Eigen::Isometry3f& mesh_from_model,
                  const Eigen::Vector3f& direction) {
    int n = 0;
    for (const Surfel& s : model.surfels)
        if ((mesh_from_model.linear() * s.normal).dot(direction) > 0.9f) ++n;
    return n;
}

TEST(SurfelFusion, ATurningBoxGrowsTheModelAndProjectsToItsMask) {
    const auto box = TexturedBox();
    const RenderedView first = Render(box, Turning(0));
    Preimage preimage;
    ASSERT_TRUE(preimage.Init(first.rgb, first.depth_mm, Camera(), first.mask, 0));
    const Eigen::Isometry3f mesh_from_model =
        Turning(0).inverse() * preimage.Model().camera_from_object;
    constexpr int kFrames = 40;  // 120 degrees about the vertical
    // The faces the first view does not see but the last one does (normals facing away from,
    // then towards the camera).
    std::vector<Eigen::Vector3f> revealed;
    const std::array<Eigen::Vector3f, 4> sides = {
        Eigen::Vector3f::UnitX(), -Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitZ(),
        -Eigen::Vector3f::UnitZ()};
    for (const auto& n : sides)
        if ((Turning(0).linear() * n).z() > 0 && (Turning(kFrames).linear() * n).z() < -0.5f)
            revealed.push_back(n);
    ASSERT_EQ(revealed.size(), 1u);
    ASSERT_EQ(SurfelsFacing(preimage.Model(), mesh_from_model, revealed[0]), 0);

    const size_t initial = preimage.Model().surfels.size();
    int fitted = 0;
    RenderedView view;
    for (int i = 1; i <= kFrames; ++i) {
        view = Render(box, Turning(i));
        const PreimageStep step =
            preimage.Track(view.rgb, view.depth_mm, Camera(), view.mask, Centroid(view.mask), i);
        fitted += step.fitted ? 1 : 0;
        const Eigen::Isometry3f truth = Turning(i) * mesh_from_model;
        // Looser while a face turns edge-on (fewer constraints along the remaining faces). With
        // the degenerate-direction rule (the default), the weak directions go to a prior that
        // centres the model's visible surfels on the mask's centroid, which the face not yet
        // fused pulls ahead: 1.2 cm at the worst frame (0.4 cm with plain LDLT).
        ASSERT_LT(DistanceM(preimage.Model().camera_from_object, truth), 0.015f) << "frame " << i;
        ASSERT_LT(AngleDeg(preimage.Model().camera_from_object, truth), 2.0f) << "frame " << i;
    }
    EXPECT_EQ(fitted, kFrames);
    EXPECT_LT(DistanceM(preimage.Model().camera_from_object, Turning(kFrames) * mesh_from_model),
              0.005f);
    // It grows by the revealed face (below), not by copies of the faces it has (issue 18).
    EXPECT_GT(preimage.Model().surfels.size(), initial + 1000);
    EXPECT_GT(SurfelsFacing(preimage.Model(), mesh_from_model, revealed[0]), 1000);
    preimage.Model().CheckInvariant();

    const ProjectedMask projected =
        ProjectModel(preimage.Model(), Turning(kFrames) * mesh_from_model, Camera(), ImageSize(),
                     preimage.Options().projection);
    EXPECT_GT(MaskIou(projected.mask, view.mask), 0.85);
    // Its box is the true mask's (the aspect the snapshots see is fitted on it: MaskBoxFit).
    const cv::Rect truth_box = cv::boundingRect(view.mask);
    EXPECT_NEAR(static_cast<float>(projected.box.width) / static_cast<float>(projected.box.height),
                static_cast<float>(truth_box.width) / static_cast<float>(truth_box.height), 0.1);
}

}  // namespace
}  // namespace rgbdbench::preimage
