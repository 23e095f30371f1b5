#include "harness/synth/Props.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "harness/synth/Primitives.h"

namespace rgbdbench::synth {

namespace {

// Pastes texture, resized to rect, into canvas (a cylinder's side: u across, v down).
void Paste(cv::Mat& canvas, const cv::Mat& texture, const cv::Rect& rect) {
    cv::Mat resized;
    cv::resize(texture, resized, rect.size(), 0, 0, cv::INTER_AREA);
    resized.copyTo(canvas(rect));
}

Eigen::Isometry3f Place(float x, float y, float z, float roll_deg = 0) {
    Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
    pose.translate(Eigen::Vector3f(x, y, z));
    pose.rotate(Eigen::AngleAxisf(static_cast<float>(Rad(roll_deg)), Eigen::Vector3f::UnitZ()));
    return pose;
}

Mesh SolidBox(const Eigen::Vector3f& size_m, const Material& m) {
    return MakeBox(size_m, {m, m, m, m, m, m});
}

// A "C" of three bars on the +x side of an object, from x0 outwards: a handle.
void AddHandle(Mesh& mesh, float x0, float height_m, float reach_m, float bar_m,
               const Material& m) {
    AppendMesh(mesh, SolidBox({reach_m, bar_m, bar_m}, m),
               Place(x0 + reach_m / 2, -height_m / 2, 0));
    AppendMesh(mesh, SolidBox({reach_m, bar_m, bar_m}, m),
               Place(x0 + reach_m / 2, height_m / 2, 0));
    AppendMesh(mesh, SolidBox({bar_m, height_m + bar_m, bar_m}, m), Place(x0 + reach_m, 0, 0));
}

// Side texture of a cylinder: noise around color, with a print over the front (-z) half.
cv::Mat FrontPrintedSide(Rng& rng, const cv::Vec3b& color, const cv::Mat& print, double front_share,
                         double top, double bottom) {
    cv::Mat side = MakeNoiseTexture(256, 32, color, 10, rng);
    const int width = static_cast<int>(std::lround(256 * front_share));
    const cv::Rect rect(128 - width / 2, static_cast<int>(256 * top), width,
                        static_cast<int>(256 * (bottom - top)));
    Paste(side, print, rect);
    // The side's u = 0 faces -z (Primitives.h): centre the print there.
    cv::Mat front_centred;
    cv::hconcat(side.colRange(128, 256), side.colRange(0, 128), front_centred);
    return front_centred;
}

}  // namespace

double Rad(double deg) { return deg * kPi / 180.0; }

Eigen::Isometry3d Pose(const Eigen::Vector3d& t, double yaw_deg, double pitch_deg,
                       double roll_deg) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(t);
    pose.rotate(Eigen::AngleAxisd(Rad(yaw_deg), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(Rad(pitch_deg), Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(Rad(roll_deg), Eigen::Vector3d::UnitZ()));
    return pose;
}

PinholeCamera LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double scale) {
    PinholeCamera camera;
    camera.width_px = static_cast<int>(std::lround(640 * scale));
    camera.height_px = static_cast<int>(std::lround(480 * scale));
    camera.fx = camera.fy = 575.8157496 * scale;
    camera.cx = (camera.width_px - 1) / 2.0;
    camera.cy = (camera.height_px - 1) / 2.0;
    const Eigen::Vector3d z = (target - eye).normalized();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
    const Eigen::Vector3d y = z.cross(x);
    Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
    world_from_camera.linear() << x, y, z;
    world_from_camera.translation() = eye;
    camera.camera_from_world = world_from_camera.inverse();
    return camera;
}

double Smooth(double s) { return 0.5 - 0.5 * std::cos(kPi * std::clamp(s, 0.0, 1.0)); }

uint32_t NameSeed(uint32_t seed, const std::string& name) {
    uint32_t h = 2166136261u;
    for (char c : name) h = (h ^ static_cast<uint8_t>(c)) * 16777619u;
    std::seed_seq seq{seed, h};
    uint32_t out;
    seq.generate(&out, &out + 1);
    return out;
}

Material Textured(cv::Mat texture) {
    Material m;
    m.texture = std::move(texture);
    return m;
}

Material Plain(double r, double g, double b) {
    Material m;
    m.color = Eigen::Vector3f(static_cast<float>(r), static_cast<float>(g), static_cast<float>(b));
    return m;
}

cv::Vec3b RandomHue(Rng& rng, int lo, int hi) {
    std::uniform_int_distribution<int> v(lo, hi);
    return cv::Vec3b(static_cast<uchar>(v(rng)), static_cast<uchar>(v(rng)),
                     static_cast<uchar>(v(rng)));
}

MeshPtr Share(Mesh mesh) { return std::make_shared<const Mesh>(std::move(mesh)); }

MeshPtr MakeBook(Rng& rng, const cv::Vec3b& cover, const Eigen::Vector3f& size_m) {
    const cv::Vec3b back_cover(static_cast<uchar>(cover[0] * 0.8),
                               static_cast<uchar>(cover[1] * 0.8),
                               static_cast<uchar>(cover[2] * 0.8));
    return Share(
        MakeBox(size_m, {Textured(MakePageEdgeTexture(64, 256, rng)),      // +x: page edges
                         Textured(MakeSpineTexture(48, 320, cover, rng)),  // -x: spine
                         Textured(MakePageEdgeTexture(256, 64, rng)),      // +y: bottom edges
                         Textured(MakePageEdgeTexture(256, 64, rng)),      // -y: top edges
                         Textured(MakeBookCoverTexture(240, 320, back_cover, rng)),  // +z: back
                         Textured(MakeBookCoverTexture(240, 320, cover, rng))}));    // -z: front
}

MeshPtr MakeCarton(Rng& rng, const cv::Vec3b& color, const Eigen::Vector3f& size_m) {
    const Material side = Textured(MakeStripeTexture(128, 32, 0, color, RandomHue(rng)));
    const Material top = Textured(MakeNoiseTexture(64, 16, color, 15, rng));
    return Share(
        MakeBox(size_m,
                {side, side, top, top, Textured(MakeCartonTexture(200, 280, RandomHue(rng), rng)),
                 Textured(MakeCartonTexture(200, 280, color, rng))},
                2));
}

MeshPtr MakeCup(Rng& rng, const cv::Vec3b& color, float radius_m, float height_m) {
    cv::Mat side = MakeNoiseTexture(256, 32, color, 8, rng);
    const cv::Vec3b band = RandomHue(rng, 180, 250);
    for (int y = 100; y < 150; ++y)
        for (int x = 0; x < 256; ++x)
            if ((x / 32) % 2 == 0 || y < 108 || y > 142) side.at<cv::Vec3b>(y, x) = band;
    return Share(MakeCylinder(radius_m, height_m, Textured(side), Plain(0.3, 0.28, 0.25)));
}

MeshPtr MakeBall(const cv::Vec3b& a, const cv::Vec3b& b, float radius_m) {
    return Share(MakeSphere(radius_m, Textured(MakeCheckerTexture(128, 8, a, b)), 32));
}

MeshPtr MakeMug(Rng& rng, const cv::Vec3b& color, float radius_m, float height_m) {
    const cv::Mat print = MakeBookCoverTexture(160, 200, RandomHue(rng, 120, 240), rng);
    Mesh mug = MakeCylinder(radius_m, height_m,
                            Textured(FrontPrintedSide(rng, color, print, 0.4, 0.12, 0.88)),
                            Plain(0.25, 0.22, 0.2));
    const Material glaze = Textured(MakeNoiseTexture(32, 8, color, 8, rng));
    AddHandle(mug, radius_m - 0.004f, 0.55f * height_m, 0.035f, 0.012f, glaze);
    return Share(std::move(mug));
}

MeshPtr MakeBottle(Rng& rng, const cv::Vec3b& color, float radius_m, float body_m) {
    const float shoulder = 0.03f, neck = 0.05f, cap = 0.022f;
    const float half = (body_m + shoulder + neck + cap) / 2;
    const cv::Mat label = MakeCartonTexture(220, 160, RandomHue(rng, 150, 250), rng);
    const Material glass = Textured(MakeNoiseTexture(64, 16, color, 12, rng));
    const Material body = Textured(FrontPrintedSide(rng, color, label, 0.7, 0.25, 0.8));
    Mesh bottle;
    AppendMesh(bottle, MakeCylinder(radius_m, body_m, body, glass), Place(0, half - body_m / 2, 0));
    AppendMesh(bottle, MakeCylinder(0.72f * radius_m, shoulder, glass, glass),
               Place(0, half - body_m - shoulder / 2, 0));
    AppendMesh(bottle, MakeCylinder(0.36f * radius_m, neck, glass, glass),
               Place(0, half - body_m - shoulder - neck / 2, 0));
    const Material cap_color = Textured(MakeNoiseTexture(32, 8, RandomHue(rng, 20, 240), 10, rng));
    AppendMesh(bottle, MakeCylinder(0.42f * radius_m, cap, cap_color, cap_color),
               Place(0, -half + cap / 2, 0));
    return Share(std::move(bottle));
}

MeshPtr MakeToy(Rng& rng) {
    const cv::Vec3b tone = RandomHue(rng, 60, 220), limb_tone = RandomHue(rng, 40, 200);
    const Material skin = Textured(MakeNoiseTexture(64, 12, tone, 14, rng));
    const Material limb = Textured(MakeNoiseTexture(64, 12, limb_tone, 14, rng));
    cv::Mat face = MakeNoiseTexture(128, 16, tone, 8, rng);
    cv::circle(face, {40, 52}, 14, cv::Scalar(250, 250, 250), cv::FILLED, cv::LINE_AA);
    cv::circle(face, {88, 52}, 14, cv::Scalar(250, 250, 250), cv::FILLED, cv::LINE_AA);
    cv::circle(face, {42, 54}, 6, cv::Scalar(20, 20, 30), cv::FILLED, cv::LINE_AA);
    cv::circle(face, {86, 54}, 6, cv::Scalar(20, 20, 30), cv::FILLED, cv::LINE_AA);
    cv::rectangle(face, cv::Rect(36, 88, 56, 12), cv::Scalar(190, 40, 40), cv::FILLED);
    const Material chest = Textured(MakeCartonTexture(160, 180, RandomHue(rng), rng));
    const Material back = Textured(MakeStripeTexture(128, 24, 35, tone, RandomHue(rng)));
    const float top = -0.1425f;
    Mesh toy;
    AppendMesh(toy, MakeBox({0.12f, 0.13f, 0.08f}, {skin, skin, skin, skin, back, chest}, 2),
               Place(0, top + 0.075f + 0.065f, 0));
    AppendMesh(toy,
               MakeBox({0.085f, 0.075f, 0.075f}, {skin, skin, skin, skin, skin, Textured(face)}),
               Place(0.005f, top + 0.0375f, 0));
    AppendMesh(toy, SolidBox({0.034f, 0.12f, 0.034f}, limb), Place(0.085f, top + 0.07f, 0, -12));
    AppendMesh(toy, SolidBox({0.034f, 0.09f, 0.034f}, limb), Place(-0.079f, top + 0.135f, 0, 8));
    AppendMesh(toy, SolidBox({0.045f, 0.08f, 0.05f}, limb), Place(-0.032f, -top - 0.04f, 0));
    AppendMesh(toy, SolidBox({0.045f, 0.08f, 0.05f}, limb), Place(0.032f, -top - 0.04f, 0));
    AppendMesh(
        toy,
        SolidBox({0.08f, 0.085f, 0.045f}, Textured(MakeCheckerTexture(64, 4, limb_tone, tone))),
        Place(0, top + 0.14f, 0.0625f));
    return Share(std::move(toy));
}

MeshPtr MakeKettle(Rng& rng, const cv::Vec3b& color) {
    const float radius = 0.075f, height = 0.15f;
    const cv::Mat print = MakeBookCoverTexture(180, 200, RandomHue(rng, 140, 250), rng);
    const Material metal = Textured(MakeNoiseTexture(64, 16, color, 10, rng));
    const Material dark = Plain(0.12, 0.11, 0.1);
    Mesh kettle;
    AppendMesh(kettle,
               MakeCylinder(radius, height,
                            Textured(FrontPrintedSide(rng, color, print, 0.42, 0.1, 0.9)), metal),
               Place(0, 0.02f, 0));
    AppendMesh(kettle, MakeCylinder(0.05f, 0.02f, metal, metal),
               Place(0, 0.02f - height / 2 - 0.01f, 0));
    AppendMesh(kettle, MakeCylinder(0.012f, 0.02f, dark, dark),
               Place(0, 0.02f - height / 2 - 0.03f, 0));
    AppendMesh(kettle, SolidBox({0.1f, 0.026f, 0.026f}, metal),
               Place(radius + 0.03f, 0.0f, 0, -38));
    Mesh handle;
    AddHandle(handle, 0.0f, 0.1f, 0.045f, 0.016f, dark);
    Eigen::Isometry3f flip = Place(-radius + 0.004f, 0.01f, 0);
    flip.rotate(Eigen::AngleAxisf(static_cast<float>(kPi), Eigen::Vector3f::UnitY()));
    AppendMesh(kettle, handle, flip);
    return Share(std::move(kettle));
}

MeshPtr MakeOccluder(Rng& rng, const Eigen::Vector3f& size_m) {
    const Material face = Textured(MakeNoiseTexture(128, 24, RandomHue(rng, 60, 160), 25, rng));
    return Share(MakeBox(size_m, {face, face, face, face, face, face}, 2));
}

std::vector<SceneObject> MakeRoom(Rng& rng) {
    std::vector<SceneObject> room;
    auto add = [&](Mesh mesh, const Eigen::Isometry3d& pose) {
        room.push_back({Share(std::move(mesh)), pose, 0});
    };
    // Floor (y = 1.1, the camera is 1.1 m above it), back wall at z = 3.8, side walls.
    add(MakeRectangle({6.0f, 5.0f}, Textured(MakeWoodTexture(512, 8, {150, 110, 70}, rng)), 12, 3),
        Pose({0, 1.1, 2.3}, 0, 90));
    add(MakeRectangle({6.0f, 2.8f}, Textured(MakeNoiseTexture(256, 40, {200, 196, 180}, 18, rng)),
                      12, 3),
        Pose({0, -0.3, 3.8}));
    add(MakeRectangle({5.0f, 2.8f},
                      Textured(MakeStripeTexture(256, 48, 0, {170, 185, 200}, {150, 165, 185})), 12,
                      3),
        Pose({-2.4, -0.3, 1.3}, 90));
    add(MakeRectangle({5.0f, 2.8f}, Textured(MakeNoiseTexture(256, 30, {185, 175, 160}, 14, rng)),
                      12, 3),
        Pose({2.4, -0.3, 1.3}, -90));
    // A framed poster on the back wall and a shelf with boxes.
    add(MakeRectangle({0.9f, 0.6f}, Textured(MakeCartonTexture(300, 200, {60, 90, 140}, rng)), 2),
        Pose({-0.9, -0.35, 3.79}));
    const cv::Vec3b shelf_tone(120, 95, 70);
    add(MakeBox({1.2f, 0.9f, 0.35f},
                {Textured(MakeWoodTexture(128, 4, shelf_tone, rng)),
                 Textured(MakeWoodTexture(128, 4, shelf_tone, rng)),
                 Textured(MakeWoodTexture(128, 4, shelf_tone, rng)),
                 Textured(MakeWoodTexture(128, 4, shelf_tone, rng)),
                 Textured(MakeWoodTexture(128, 4, shelf_tone, rng)),
                 Textured(MakeWoodTexture(256, 3, shelf_tone, rng))},
                2),
        Pose({1.3, 0.65, 3.6}));
    for (int i = 0; i < 3; ++i) {
        const float h = 0.15f + 0.07f * i;
        Rng box_rng(rng());
        Mesh clutter = *MakeCarton(box_rng, RandomHue(rng), {0.22f, h, 0.2f});
        add(std::move(clutter), Pose({0.95 + 0.28 * i, 0.2 - h / 2, 3.55}, 10.0 * i));
    }
    // Table: top at y = 0.35 (0.75 m high), z from 1.3 to 2.5.
    const cv::Vec3b table_tone(170, 130, 90);
    add(MakeBox({1.8f, 0.75f, 1.2f},
                {Textured(MakeWoodTexture(128, 3, table_tone, rng)),
                 Textured(MakeWoodTexture(128, 3, table_tone, rng)),
                 Textured(MakeWoodTexture(128, 3, table_tone, rng)),
                 Textured(MakeWoodTexture(256, 6, table_tone, rng)),
                 Textured(MakeWoodTexture(128, 3, table_tone, rng)),
                 Textured(MakeWoodTexture(256, 4, {130, 100, 75}, rng))},
                6),
        Pose({0, 0.725, 1.9}));
    return room;
}

std::vector<SceneObject> MakeRoomAllAround(Rng& rng) {
    std::vector<SceneObject> room = MakeRoom(rng);
    auto add = [&](Mesh mesh, const Eigen::Isometry3d& pose) {
        room.push_back({Share(std::move(mesh)), pose, 0});
    };
    // The floor in front of MakeRoom's (which starts at z = -0.2) and the wall at z = -1.2,
    // facing +z; a door, a picture and a cabinet on it.
    add(MakeRectangle({6.0f, 1.0f}, Textured(MakeWoodTexture(256, 4, {140, 104, 68}, rng)), 12, 1),
        Pose({0, 1.1, -0.7}, 0, 90));
    add(MakeRectangle({4.8f, 2.8f}, Textured(MakeNoiseTexture(256, 36, {190, 200, 185}, 16, rng)),
                      12, 3),
        Pose({0, -0.3, -1.2}, 180));
    add(MakeRectangle({0.9f, 2.0f}, Textured(MakeWoodTexture(128, 5, {120, 80, 50}, rng)), 4),
        Pose({-1.0, 0.1, -1.19}, 180));
    add(MakeRectangle({0.7f, 0.5f}, Textured(MakeBookCoverTexture(280, 200, RandomHue(rng), rng)),
                      2),
        Pose({0.6, -0.45, -1.19}, 180));
    const cv::Vec3b cabinet_tone = RandomHue(rng, 90, 200);
    const Material cabinet_side = Textured(MakeNoiseTexture(128, 20, cabinet_tone, 10, rng));
    add(MakeBox(
            {1.0f, 0.8f, 0.4f},
            {cabinet_side, cabinet_side, cabinet_side, cabinet_side,
             Textured(MakeStripeTexture(256, 128, 0, cabinet_tone, RandomHue(rng))), cabinet_side},
            2),
        Pose({1.4, 0.7, -0.98}));
    return room;
}

FrameScene StaticCameraScene(const ScriptContext& context) {
    FrameScene scene;
    scene.camera = LookAt({0, -0.2, 0}, {0, 0.3, 2.0}, context.scale);
    scene.objects = *context.room;
    return scene;
}

SequenceScript MakeScript(std::string name, std::string tests, std::vector<std::string> categories,
                          int frames, MeshPtr target, std::function<FrameScene(int)> frame_at) {
    SequenceScript s;
    s.name = std::move(name);
    s.tests = std::move(tests);
    s.categories = std::move(categories);
    s.frame_count = frames;
    s.target_mesh = std::move(target);
    s.frame_at = std::move(frame_at);
    return s;
}

}  // namespace rgbdbench::synth
