#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "harness/common/Error.h"
#include "harness/synth/Primitives.h"
#include "harness/synth/Rasterizer.h"

namespace rgbdbench::synth {
namespace {

FrameScene SquareScene(double z_m, double size_m) {
    FrameScene scene;
    scene.camera.width_px = 200;
    scene.camera.height_px = 160;
    scene.camera.fx = scene.camera.fy = 100;
    scene.camera.cx = 100;
    scene.camera.cy = 80;
    Material white;
    scene.objects.push_back(
        {std::make_shared<const Mesh>(
             MakeRectangle({static_cast<float>(size_m), static_cast<float>(size_m)}, white, 3)),
         Eigen::Isometry3d(Eigen::Translation3d(0, 0, z_m)), 7});
    return scene;
}

TEST(Rasterizer, AFrontoParallelSquareCoversItsProjectionAtItsDepth) {
    // 0.5 m at 2 m with f = 100 px: 25 px wide, from u = 87.5 to 112.5 -> pixel centres 88..112.
    const RenderedFrame frame = RenderScene(SquareScene(2.0, 0.5));
    cv::Mat target = frame.object_id == 7;
    const cv::Rect box = cv::boundingRect(target);
    EXPECT_EQ(box, cv::Rect(88, 68, 25, 25));
    EXPECT_EQ(cv::countNonZero(target), 25 * 25);
    double lo, hi;
    cv::minMaxLoc(frame.depth_m, &lo, &hi, nullptr, nullptr, target);
    EXPECT_NEAR(lo, 2.0, 1e-5);
    EXPECT_NEAR(hi, 2.0, 1e-5);
    EXPECT_EQ(frame.depth_m.at<float>(0, 0), 0.0f);  // nothing drawn there
}

TEST(Rasterizer, NearerSurfacesWinTheDepthTest) {
    FrameScene scene = SquareScene(2.0, 0.5);
    FrameScene front = SquareScene(1.0, 0.1);
    front.objects[0].id = 9;
    scene.objects.push_back(front.objects[0]);
    const RenderedFrame frame = RenderScene(scene);
    EXPECT_EQ(frame.object_id.at<uint8_t>(80, 100), 9);
    EXPECT_NEAR(frame.depth_m.at<float>(80, 100), 1.0f, 1e-5);
    EXPECT_EQ(frame.object_id.at<uint8_t>(70, 90), 7);
    // Silhouettes ignore occlusion.
    const cv::Mat alone = RenderSilhouette(*scene.objects[0].mesh,
                                           scene.objects[0].world_from_object, scene.camera, 10);
    EXPECT_EQ(cv::countNonZero(alone), 25 * 25);
}

TEST(Rasterizer, GeometryBehindTheCameraIsClippedNotMirrored) {
    // A floor from z = -5 to z = 5 below the camera: only its visible half is drawn, all in the
    // lower half of the image, at positive depth.
    FrameScene scene = SquareScene(0, 10);
    scene.objects[0].world_from_object =
        Eigen::Translation3d(0, 1, 0) * Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitX());
    const RenderedFrame frame = RenderScene(scene);
    const cv::Rect drawn = cv::boundingRect(frame.object_id == 7);
    EXPECT_GT(drawn.area(), 0);
    EXPECT_GT(drawn.y, 80);  // below the horizon at cy = 80
    double lo;
    cv::minMaxLoc(frame.depth_m, &lo, nullptr, nullptr, nullptr, frame.object_id == 7);
    EXPECT_GE(lo, kNearPlaneM - 1e-6);
}

TEST(Rasterizer, LambertShadingFollowsTheLight) {
    FrameScene scene = SquareScene(2.0, 0.5);
    scene.lighting.ambient = 0.2;
    scene.lighting.diffuse = 0.6;
    scene.lighting.color = {1, 1, 1};
    scene.lighting.direction_to_light = {0, 0, -1};  // towards the camera: n.l = 1
    EXPECT_NEAR(RenderScene(scene).rgb.at<cv::Vec3b>(80, 100)[0], 204, 1);
    scene.lighting.direction_to_light = {1, 0, 0};  // grazing: n.l = 0
    EXPECT_NEAR(RenderScene(scene).rgb.at<cv::Vec3b>(80, 100)[0], 51, 1);
}

TEST(Primitives, MeshesSatisfyTheirInvariant) {
    Material m;
    EXPECT_NO_THROW(CheckMesh(MakeBox({1, 2, 3}, {m, m, m, m, m, m}, 2), "box"));
    EXPECT_NO_THROW(CheckMesh(MakeCylinder(0.1f, 0.2f, m, m), "cylinder"));
    EXPECT_NO_THROW(CheckMesh(MakeSphere(0.1f, m), "sphere"));
    Mesh broken = MakeSphere(0.1f, m);
    broken.triangles[0].vertices[1] = 100000;
    EXPECT_THROW(CheckMesh(broken, "broken"), harness::Error);
}

}  // namespace
}  // namespace rgbdbench::synth
