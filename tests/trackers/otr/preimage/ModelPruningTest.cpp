// The model's bound, rule by rule: a surfel the frame keeps contradicting goes (and one it
// cannot see stays), the budget keeps the best surfels.
#include "preimage/ModelPruning.h"

#include <gtest/gtest.h>

namespace rgbdbench::preimage {
namespace {

Surfel At(float x, float y, float z, const Eigen::Vector3f& normal, float confidence,
          int frame = 0) {
    Surfel s;
    s.position = {x, y, z};
    s.normal = normal.normalized();
    s.color = {100, 100, 100};
    s.radius_m = 0.002f;
    s.confidence = confidence;
    s.last_update_frame = frame;
    return s;
}

const Eigen::Vector3f kTowardsCamera(0, 0, -1);

// One surfel 1 m in front of the camera at the principal point, seen by a 64x64 image.
struct OneSurfelScene {
    PinholeCamera camera{500, 500, 32, 32};
    SurfelModel model;
    cv::Mat depth = cv::Mat(64, 64, CV_16UC1, cv::Scalar(1000));
    cv::Mat target = cv::Mat(64, 64, CV_8U, cv::Scalar(255));
    cv::Rect support{0, 0, 64, 64};
    PruningOptions options;
    OneSurfelScene() {
        model.surfels = {At(0, 0, 1, kTowardsCamera, 5)};
        options.remove_after_misses = 3;
    }
    int Step() { return RemoveContradicted(depth, target, support, camera, options, model); }
};

TEST(ModelPruning, ASurfelTheMaskKeepsRejectingIsRemovedAfterItsMisses) {
    OneSurfelScene scene;
    scene.target.at<uint8_t>(32, 32) = 0;
    EXPECT_EQ(scene.Step(), 0);
    EXPECT_EQ(scene.Step(), 0);
    EXPECT_EQ(scene.model.surfels[0].misses, 2);
    EXPECT_EQ(scene.Step(), 1);
    EXPECT_TRUE(scene.model.Empty());
}

TEST(ModelPruning, AConfirmingFrameClearsTheMisses) {
    OneSurfelScene scene;
    scene.target.at<uint8_t>(32, 32) = 0;
    scene.Step();
    scene.Step();
    scene.target.at<uint8_t>(32, 32) = 255;
    scene.Step();
    EXPECT_EQ(scene.model.surfels[0].misses, 0);
}

TEST(ModelPruning, SeeingThroughASurfelIsAMiss) {
    OneSurfelScene scene;
    scene.depth.at<uint16_t>(32, 32) = 1500;  // the measured surface is behind it
    scene.Step();
    EXPECT_EQ(scene.model.surfels[0].misses, 1);
}

TEST(ModelPruning, NoEvidenceWhenCoveredUnmeasuredOutsideTheSupportOrFacingAway) {
    OneSurfelScene scene;
    scene.target.setTo(0);                   // would be a miss wherever there is evidence
    scene.depth.at<uint16_t>(32, 32) = 700;  // something in front of it
    scene.Step();
    scene.depth.at<uint16_t>(32, 32) = 0;  // no measurement
    scene.Step();
    scene.depth.at<uint16_t>(32, 32) = 1000;
    scene.support = cv::Rect(0, 0, 16, 16);  // decided elsewhere only
    scene.Step();
    scene.support = cv::Rect(0, 0, 64, 64);
    scene.model.surfels[0].normal = -kTowardsCamera;  // seen from behind
    scene.Step();
    EXPECT_EQ(scene.model.surfels[0].misses, 0);
    scene.options.remove_after_misses = 0;  // off: nothing is counted or removed
    scene.model.surfels[0].normal = kTowardsCamera;
    EXPECT_EQ(scene.Step(), 0);
    EXPECT_EQ(scene.model.surfels[0].misses, 0);
}

TEST(ModelPruning, TheBudgetKeepsStableThenRecentSurfels) {
    SurfelModel model;
    model.surfels = {At(0, 0, 1, kTowardsCamera, 1, 9),      // unstable, recent
                     At(0, 0, 2, kTowardsCamera, 5, 1),      // stable, old
                     At(0, 0, 3, kTowardsCamera, 4, 7),      // stable, recent
                     At(0, 0, 4, kTowardsCamera, 0.5f, 2)};  // unstable, old
    EXPECT_EQ(EnforceBudget(0, 3.0f, model), 0);             // unlimited
    EXPECT_EQ(EnforceBudget(2, 3.0f, model), 2);
    ASSERT_EQ(model.surfels.size(), 2u);
    for (const Surfel& s : model.surfels) EXPECT_GE(s.confidence, 3.0f);
    EXPECT_EQ(EnforceBudget(2, 3.0f, model), 0);
}

}  // namespace
}  // namespace rgbdbench::preimage
