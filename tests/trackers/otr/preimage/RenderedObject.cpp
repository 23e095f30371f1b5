#include "RenderedObject.h"

#include <cmath>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "harness/synth/KinectDepthModel.h"
#include "harness/synth/Primitives.h"
#include "harness/synth/Rasterizer.h"
#include "harness/synth/Scene.h"
#include "harness/synth/Texture.h"

namespace rgbdbench::preimage::testing {

namespace {

constexpr uint8_t kObjectId = 7;

synth::Material Noise(const cv::Vec3b& base, int seed) {
    synth::Rng rng(static_cast<unsigned>(seed));
    synth::Material m;
    m.texture = synth::MakeNoiseTexture(128, 12, base, 60, rng);
    return m;
}

synth::PinholeCamera SynthCamera() { return synth::PinholeCamera{}; }

}  // namespace

synth::MeshPtr TexturedBox() {
    return std::make_shared<const synth::Mesh>(synth::MakeBox(
        Eigen::Vector3f(0.20f, 0.15f, 0.10f),
        {Noise({200, 60, 60}, 1), Noise({60, 200, 60}, 2), Noise({60, 60, 200}, 3),
         Noise({200, 200, 60}, 4), Noise({200, 60, 200}, 5), Noise({60, 200, 200}, 6)},
        6));
}

synth::MeshPtr TexturedBoard(float width_m, float height_m) {
    return TexturedBoard(width_m, height_m, {120, 160, 200}, 8);
}

synth::MeshPtr TexturedBoard(float width_m, float height_m, const cv::Vec3b& base, int seed) {
    const synth::Material m = Noise(base, seed);
    return std::make_shared<const synth::Mesh>(
        synth::MakeBox(Eigen::Vector3f(width_m, height_m, 0.004f), {m, m, m, m, m, m}, 6));
}

synth::MeshPtr TwoFacedBoard(float width_m, float height_m, float likeness) {
    const cv::Vec3b base(120, 160, 200);
    // The faces' seeds are used by no other scene nor the wall (9); the edges are TexturedBoard's.
    const synth::Material edge = Noise(base, 8), plus_z = Noise(base, 11);
    synth::Material minus_z = Noise(base, 12);
    cv::addWeighted(plus_z.texture, likeness, minus_z.texture, 1.0 - likeness, 0.0,
                    minus_z.texture);
    return std::make_shared<const synth::Mesh>(synth::MakeBox(
        Eigen::Vector3f(width_m, height_m, 0.004f), {edge, edge, edge, edge, plus_z, minus_z}, 6));
}

synth::MeshPtr TexturedSphere(float radius_m) {
    return std::make_shared<const synth::Mesh>(
        synth::MakeSphere(radius_m, Noise(kSphereColour, 7), 48));
}

PinholeCamera Camera() {
    const synth::PinholeCamera c = SynthCamera();
    return {static_cast<float>(c.fx), static_cast<float>(c.fy), static_cast<float>(c.cx),
            static_cast<float>(c.cy)};
}

cv::Size ImageSize() { return {SynthCamera().width_px, SynthCamera().height_px}; }

namespace {

synth::RenderedFrame RenderFrame(const synth::MeshPtr& mesh,
                                 const Eigen::Isometry3f& camera_from_object,
                                 const synth::MeshPtr& other = nullptr,
                                 const Eigen::Isometry3f& camera_from_other = {}) {
    synth::FrameScene scene;
    scene.camera = SynthCamera();  // camera frame = world frame
    static const synth::MeshPtr wall = std::make_shared<const synth::Mesh>(
        synth::MakeRectangle(Eigen::Vector2f(6, 5), Noise({120, 120, 120}, 9), 4, 4));
    synth::SceneObject back;
    back.mesh = wall;
    back.world_from_object = Eigen::Translation3d(0, 0, 2.5) * Eigen::Isometry3d::Identity();
    back.id = 1;
    synth::SceneObject target;
    target.mesh = mesh;
    target.world_from_object = camera_from_object.cast<double>();
    target.id = kObjectId;
    scene.objects = {back};
    if (mesh != nullptr) scene.objects.push_back(target);
    if (other != nullptr) {
        synth::SceneObject second;
        second.mesh = other;
        second.world_from_object = camera_from_other.cast<double>();
        second.id = 2;
        scene.objects.push_back(second);
    }
    return synth::RenderScene(scene);
}

}  // namespace

RenderedView RenderWith(const synth::MeshPtr& mesh, const Eigen::Isometry3f& camera_from_object,
                        const synth::MeshPtr& other, const Eigen::Isometry3f& camera_from_other) {
    const synth::RenderedFrame frame =
        RenderFrame(mesh, camera_from_object, other, camera_from_other);
    RenderedView view;
    view.rgb = frame.rgb;
    frame.depth_m.convertTo(view.depth_mm, CV_16U, 1000.0);
    view.mask = frame.object_id == kObjectId;
    return view;
}

RenderedView Render(const synth::MeshPtr& mesh, const Eigen::Isometry3f& camera_from_object) {
    return RenderWith(mesh, camera_from_object, nullptr, Eigen::Isometry3f::Identity());
}

RenderedView RenderWithSensorNoise(const synth::MeshPtr& mesh,
                                   const Eigen::Isometry3f& camera_from_object, std::mt19937& rng) {
    const synth::RenderedFrame frame = RenderFrame(mesh, camera_from_object);
    RenderedView view;
    view.rgb = frame.rgb;
    view.depth_mm = synth::ApplyKinectDepthModel(frame.depth_m, synth::KinectDepthParams{}, rng);
    view.mask = frame.object_id == kObjectId;
    return view;
}

Eigen::Isometry3f PoseAt(float x, float y, float distance, float yaw_deg, float pitch_deg) {
    const float k = static_cast<float>(M_PI) / 180.0f;
    Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
    pose.linear() = (Eigen::AngleAxisf(pitch_deg * k, Eigen::Vector3f::UnitX()) *
                     Eigen::AngleAxisf(yaw_deg * k, Eigen::Vector3f::UnitY()))
                        .toRotationMatrix();
    pose.translation() = Eigen::Vector3f(x, y, distance);
    return pose;
}

float AngleDeg(const Eigen::Isometry3f& a, const Eigen::Isometry3f& b) {
    const Eigen::AngleAxisf d(a.linear().transpose() * b.linear());
    return std::abs(d.angle()) * 180.0f / static_cast<float>(M_PI);
}

float DistanceM(const Eigen::Isometry3f& a, const Eigen::Isometry3f& b) {
    return (a.translation() - b.translation()).norm();
}

double MaskIou(const cv::Mat& a, const cv::Mat& b) {
    const double inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
    return uni > 0 ? inter / uni : 0.0;
}

RgbdbenchFrame FrameOf(const RenderedView& v, int index) {
    RgbdbenchFrame f{};
    f.width = v.rgb.cols;
    f.height = v.rgb.rows;
    f.rgb = v.rgb.data;
    f.rgb_stride_bytes = static_cast<int64_t>(v.rgb.step);
    f.depth = reinterpret_cast<const uint16_t*>(v.depth_mm.data);
    f.depth_stride_bytes = static_cast<int64_t>(v.depth_mm.step);
    const PinholeCamera c = Camera();
    f.intrinsics = {c.fx, c.fy, c.cx, c.cy};
    f.frame_index = index;
    return f;
}

RgbdbenchBox BoxOf(const cv::Mat& mask) {
    const cv::Rect r = cv::boundingRect(mask);
    return {static_cast<double>(r.x), static_cast<double>(r.y), static_cast<double>(r.width),
            static_cast<double>(r.height)};
}

}  // namespace rgbdbench::preimage::testing
