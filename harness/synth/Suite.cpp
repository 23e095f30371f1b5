#include "harness/synth/Suite.h"

#include <cmath>
#include <memory>

#include "harness/common/Error.h"
#include "harness/synth/Primitives.h"
#include "harness/synth/Texture.h"

namespace rgbdbench::synth {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr uint8_t kDistractorId = 2;
constexpr uint8_t kOccluderId = 3;

double Rad(double deg) { return deg * kPi / 180.0; }

// world_from_object: translation, then yaw about y (vertical; y points down), pitch about x,
// roll about z.
Eigen::Isometry3d Pose(const Eigen::Vector3d& t, double yaw_deg = 0, double pitch_deg = 0,
                       double roll_deg = 0) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(t);
    pose.rotate(Eigen::AngleAxisd(Rad(yaw_deg), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(Rad(pitch_deg), Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(Rad(roll_deg), Eigen::Vector3d::UnitZ()));
    return pose;
}

// Camera at eye looking at target, image "down" as close to world +y as possible.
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

cv::Vec3b RandomHue(Rng& rng, int lo = 40, int hi = 210) {
    std::uniform_int_distribution<int> v(lo, hi);
    return cv::Vec3b(static_cast<uchar>(v(rng)), static_cast<uchar>(v(rng)),
                     static_cast<uchar>(v(rng)));
}

MeshPtr Share(Mesh mesh) { return std::make_shared<const Mesh>(std::move(mesh)); }

// A hardcover book, standing: width x height x thickness. Front cover faces -z (the camera).
MeshPtr MakeBook(Rng& rng, const cv::Vec3b& cover, const Eigen::Vector3f& size_m = {0.21f, 0.28f, 0.035f}) {
    const cv::Vec3b back_cover(static_cast<uchar>(cover[0] * 0.8), static_cast<uchar>(cover[1] * 0.8),
                               static_cast<uchar>(cover[2] * 0.8));
    return Share(MakeBox(size_m,
                         {Textured(MakePageEdgeTexture(64, 256, rng)),       // +x: page edges
                          Textured(MakeSpineTexture(48, 320, cover, rng)),   // -x: spine
                          Textured(MakePageEdgeTexture(256, 64, rng)),       // +y: bottom edges
                          Textured(MakePageEdgeTexture(256, 64, rng)),       // -y: top edges
                          Textured(MakeBookCoverTexture(240, 320, back_cover, rng)),  // +z: back
                          Textured(MakeBookCoverTexture(240, 320, cover, rng))}));    // -z: front
}

// A printed carton (cereal/tea box).
MeshPtr MakeCarton(Rng& rng, const cv::Vec3b& color, const Eigen::Vector3f& size_m) {
    const Material side = Textured(MakeStripeTexture(128, 32, 0, color, RandomHue(rng)));
    const Material top = Textured(MakeNoiseTexture(64, 16, color, 15, rng));
    return Share(MakeBox(size_m, {side, side, top, top,
                                  Textured(MakeCartonTexture(200, 280, RandomHue(rng), rng)),
                                  Textured(MakeCartonTexture(200, 280, color, rng))},
                         2));
}

// A mug-like cylinder with a printed band.
MeshPtr MakeCup(Rng& rng, const cv::Vec3b& color, float radius_m = 0.055f, float height_m = 0.13f) {
    cv::Mat side = MakeNoiseTexture(256, 32, color, 8, rng);
    const cv::Vec3b band = RandomHue(rng, 180, 250);
    for (int y = 100; y < 150; ++y)
        for (int x = 0; x < 256; ++x)
            if ((x / 32) % 2 == 0 || y < 108 || y > 142) side.at<cv::Vec3b>(y, x) = band;
    return Share(MakeCylinder(radius_m, height_m, Textured(side), Plain(0.3, 0.28, 0.25)));
}

MeshPtr MakeBall(Rng& rng, const cv::Vec3b& a, const cv::Vec3b& b, float radius_m = 0.06f) {
    (void)rng;
    return Share(MakeSphere(radius_m, Textured(MakeCheckerTexture(128, 8, a, b)), 32));
}

// Walls, floor, a table and some clutter: everything with id 0.
std::vector<SceneObject> MakeRoom(Rng& rng) {
    std::vector<SceneObject> room;
    auto add = [&](Mesh mesh, const Eigen::Isometry3d& pose) {
        room.push_back({Share(std::move(mesh)), pose, 0});
    };
    // Floor (y = 1.1, the camera is 1.1 m above it), back wall at z = 3.8, side walls.
    add(MakeRectangle({6.0f, 5.0f}, Textured(MakeWoodTexture(512, 8, {150, 110, 70}, rng)), 12, 3),
        Pose({0, 1.1, 2.3}, 0, 90));
    add(MakeRectangle({6.0f, 2.8f}, Textured(MakeNoiseTexture(256, 40, {200, 196, 180}, 18, rng)), 12, 3),
        Pose({0, -0.3, 3.8}));
    add(MakeRectangle({5.0f, 2.8f}, Textured(MakeStripeTexture(256, 48, 0, {170, 185, 200}, {150, 165, 185})), 12, 3),
        Pose({-2.4, -0.3, 1.3}, 90));
    add(MakeRectangle({5.0f, 2.8f}, Textured(MakeNoiseTexture(256, 30, {185, 175, 160}, 14, rng)), 12, 3),
        Pose({2.4, -0.3, 1.3}, -90));
    // A framed poster on the back wall and a shelf with boxes.
    add(MakeRectangle({0.9f, 0.6f}, Textured(MakeCartonTexture(300, 200, {60, 90, 140}, rng)), 2),
        Pose({-0.9, -0.35, 3.79}));
    const cv::Vec3b shelf_tone(120, 95, 70);
    add(MakeBox({1.2f, 0.9f, 0.35f}, {Textured(MakeWoodTexture(128, 4, shelf_tone, rng)),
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
    add(MakeBox({1.8f, 0.75f, 1.2f}, {Textured(MakeWoodTexture(128, 3, table_tone, rng)),
                                      Textured(MakeWoodTexture(128, 3, table_tone, rng)),
                                      Textured(MakeWoodTexture(128, 3, table_tone, rng)),
                                      Textured(MakeWoodTexture(256, 6, table_tone, rng)),
                                      Textured(MakeWoodTexture(128, 3, table_tone, rng)),
                                      Textured(MakeWoodTexture(256, 4, {130, 100, 75}, rng))},
                  6),
        Pose({0, 0.725, 1.9}));
    return room;
}

// A board passing in front (a hand-held folder, a person's arm...).
MeshPtr MakeOccluder(Rng& rng, const Eigen::Vector3f& size_m) {
    const Material face = Textured(MakeNoiseTexture(128, 24, RandomHue(rng, 60, 160), 25, rng));
    return Share(MakeBox(size_m, {face, face, face, face, face, face}, 2));
}

double Smooth(double s) { return 0.5 - 0.5 * std::cos(kPi * std::clamp(s, 0.0, 1.0)); }

SequenceScript Finish(std::string name, std::string tests, std::vector<std::string> categories,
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

uint32_t NameSeed(uint32_t seed, const std::string& name) {
    uint32_t h = 2166136261u;
    for (char c : name) h = (h ^ static_cast<uint8_t>(c)) * 16777619u;
    std::seed_seq seq{seed, h};
    uint32_t out;
    seq.generate(&out, &out + 1);
    return out;
}

// Everything a script needs, shared by its frame_at closure.
struct Context {
    std::shared_ptr<std::vector<SceneObject>> room;
    double scale;
};

FrameScene StaticCameraScene(const Context& c) {
    FrameScene scene;
    scene.camera = LookAt({0, -0.2, 0}, {0, 0.3, 2.0}, c.scale);
    scene.objects = *c.room;
    return scene;
}

// --- The sequences -----------------------------------------------------------------------------

SequenceScript BookTurn(uint32_t seed, double scale, int frames, const std::string& name) {
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), scale};
    MeshPtr book = MakeBook(rng, RandomHue(rng, 60, 200));
    return Finish(name, "a book turning 360 deg about its vertical axis: front, spine, back, pages, front",
                  {"rigid", "large", "slow", "no_occlusion", "passive"}, frames, book,
                  [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene = StaticCameraScene(c);
                      scene.objects.push_back(
                          {book, Pose({0.05 * std::sin(2 * kPi * s), 0.05, 1.25}, 360.0 * s, 5, 0), kTargetId});
                      return scene;
                  });
}

SequenceScript BoxOutOfPlane(uint32_t seed, int frames) {
    const std::string name = "box_out_of_plane";
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr box = MakeCarton(rng, RandomHue(rng), {0.19f, 0.27f, 0.07f});
    return Finish(name, "out-of-plane rotation (pitch and yaw up to 65 deg) while translating across the table",
                  {"rigid", "large", "slow", "no_occlusion", "passive"}, frames, box, [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene = StaticCameraScene(c);
                      scene.objects.push_back(
                          {box,
                           Pose({-0.35 + 0.7 * Smooth(s), 0.02 + 0.05 * std::sin(3 * kPi * s), 1.35},
                                65 * std::sin(2 * kPi * s), 50 * std::sin(3 * kPi * s + 0.5),
                                10 * std::sin(kPi * s)),
                           kTargetId});
                      return scene;
                  });
}

SequenceScript CupOcclusion(uint32_t seed, double scale, int frames, const std::string& name) {
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), scale};
    MeshPtr cup = MakeCup(rng, RandomHue(rng, 30, 120));
    MeshPtr board = MakeOccluder(rng, {0.3f, 0.55f, 0.02f});
    return Finish(name, "full occlusion by a board passing in front, then re-appearance",
                  {"rigid", "small", "slow", "occlusion", "passive"}, frames, cup, [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene = StaticCameraScene(c);
                      const double cup_x = -0.2 + 0.3 * s;
                      scene.objects.push_back({cup, Pose({cup_x, 0.35 - 0.065, 1.45}, 40 * s), kTargetId});
                      // The board moves right to left at 0.9 m; fully hides the cup mid-sequence.
                      const double board_x = 0.55 - 1.1 * s;
                      scene.objects.push_back({board, Pose({board_x, 0.12, 0.9}, 0, 0, 3), kOccluderId});
                      return scene;
                  });
}

SequenceScript BookOutOfView(uint32_t seed, int frames) {
    const std::string name = "book_out_of_view";
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr book = MakeBook(rng, RandomHue(rng, 60, 200), {0.17f, 0.24f, 0.03f});
    return Finish(name, "leaves the field of view to the right and comes back from the left, turned and tilted",
                  {"rigid", "large", "slow", "occlusion", "passive"}, frames, book, [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene = StaticCameraScene(c);
                      Eigen::Isometry3d pose;
                      if (s < 0.45) {  // out to the right (x = 1.1 m is well outside at z = 1.4)
                          const double t = Smooth(s / 0.45);
                          pose = Pose({-0.1 + 1.2 * t, 0.05, 1.4}, 10 * t, 0, -15 * t);
                      } else {  // back in from the left, turned 140 deg (back cover), tilted
                          const double t = Smooth((s - 0.45) / 0.55);
                          pose = Pose({-1.1 + 1.05 * t, 0.0 + 0.05 * t, 1.5}, 180 - 40 * t, -20, 25 * t);
                      }
                      scene.objects.push_back({book, pose, kTargetId});
                      return scene;
                  });
}

SequenceScript BoxDepthScale(uint32_t seed, int frames) {
    const std::string name = "box_depth_scale";
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr box = MakeCarton(rng, RandomHue(rng), {0.16f, 0.22f, 0.06f});
    return Finish(name, "scale change from depth: approaches from 3.1 m to 0.75 m and goes back (4x in size)",
                  {"rigid", "large", "slow", "no_occlusion", "passive"}, frames, box, [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene = StaticCameraScene(c);
                      const double t = 0.5 - 0.5 * std::cos(2 * kPi * s);  // 0 -> 1 -> 0
                      const double z = 3.1 - 2.35 * t;
                      scene.objects.push_back(
                          {box, Pose({0.1 - 0.1 * t, 0.25 * z / 2.0 - 0.08 * t, z}, 15 * std::sin(2 * kPi * s)),
                           kTargetId});
                      return scene;
                  });
}

SequenceScript BallFast(uint32_t seed, int frames) {
    const std::string name = "ball_fast";
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr ball = MakeBall(rng, {230, 200, 40}, {30, 60, 160});
    // Knots of a fast erratic path; linear between knots every 4 frames (20-60 px per frame).
    std::uniform_real_distribution<double> ux(-0.45, 0.45), uy(-0.25, 0.2);
    auto knots = std::make_shared<std::vector<Eigen::Vector2d>>();
    for (int k = 0; k <= frames / 4 + 1; ++k) knots->push_back({ux(rng), uy(rng)});
    (*knots)[0] = {0, 0};
    return Finish(name, "fast erratic motion: jumps of 20-60 px per frame and spin",
                  {"rigid", "small", "fast", "no_occlusion", "passive"}, frames, ball, [=](int i) {
                      FrameScene scene = StaticCameraScene(c);
                      const int k = i / 4;
                      const double t = (i % 4) / 4.0;
                      const Eigen::Vector2d p = (1 - t) * (*knots)[k] + t * (*knots)[k + 1];
                      scene.objects.push_back({ball, Pose({p.x(), p.y(), 1.2}, 25.0 * i, 13.0 * i), kTargetId});
                      return scene;
                  });
}

SequenceScript CupDistractor(uint32_t seed, int frames) {
    const std::string name = "cup_distractor";
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    const cv::Vec3b red(190, 35, 30);
    Rng twin_seed(rng());
    MeshPtr cup = MakeCup(rng, red);
    MeshPtr twin = MakeCup(twin_seed, red);  // same colour, its own print
    return Finish(name, "a cup of the same colour at another depth crosses behind, then in front of the target",
                  {"rigid", "small", "slow", "occlusion", "passive"}, frames, cup, [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene = StaticCameraScene(c);
                      const double target_x = -0.15 + 0.3 * Smooth(s);
                      scene.objects.push_back({cup, Pose({target_x, 0.35 - 0.065, 1.6}, -60 * s), kTargetId});
                      // The twin is hand-held: behind (2.1 m) moving right to left, then in front (1.1 m).
                      Eigen::Vector3d twin_pos;
                      if (s < 0.5)
                          twin_pos = {0.45 - 1.2 * s * 2 * 0.75, 0.2, 2.1};
                      else
                          twin_pos = {-0.35 + 0.8 * (s - 0.5) * 2, 0.17, 1.1};
                      scene.objects.push_back({twin, Pose(twin_pos, 90 * s), kDistractorId});
                      return scene;
                  });
}

SequenceScript BoxMovingCamera(uint32_t seed, double scale, int frames, const std::string& name) {
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), scale};
    MeshPtr box = MakeCarton(rng, RandomHue(rng), {0.2f, 0.3f, 0.1f});
    return Finish(name, "static object, moving camera: orbit of +-30 deg with a dolly in and a pan",
                  {"rigid", "large", "slow", "no_occlusion", "active"}, frames, box, [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene;
                      scene.objects = *c.room;
                      const Eigen::Vector3d object(0.1, 0.35 - 0.15, 1.7);
                      const double angle = Rad(30 * std::sin(2 * kPi * s));
                      const double distance = 1.7 - 0.6 * Smooth(2 * s < 1 ? 2 * s : 2 - 2 * s);
                      const Eigen::Vector3d eye = object + Eigen::Vector3d(-distance * std::sin(angle),
                                                                           -0.35 - 0.15 * std::sin(kPi * s),
                                                                           -distance * std::cos(angle));
                      // Look a little beside the object so that it drifts in the image.
                      const Eigen::Vector3d aim = object + Eigen::Vector3d(0.15 * std::sin(3 * kPi * s), 0, 0);
                      scene.camera = LookAt(eye, aim, c.scale);
                      scene.objects.push_back({box, Pose(object, 20), kTargetId});
                      return scene;
                  });
}

SequenceScript BookIllumination(uint32_t seed, int frames) {
    const std::string name = "book_illumination";
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr book = MakeBook(rng, RandomHue(rng, 80, 220));
    return Finish(name, "illumination change: the light dims to 20%, swings from left to right and warms up",
                  {"rigid", "large", "slow", "no_occlusion", "passive"}, frames, book, [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene = StaticCameraScene(c);
                      const double level = 0.2 + 0.8 * std::abs(std::cos(1.5 * kPi * s));
                      scene.lighting.diffuse = 0.95 * level;
                      scene.lighting.ambient = 0.08 + 0.3 * level;
                      scene.lighting.direction_to_light = {-1.0 + 2.0 * s, -0.7, -0.6};
                      scene.lighting.color = {1.0, 0.95 - 0.15 * s, 0.9 - 0.35 * s};
                      scene.objects.push_back(
                          {book, Pose({-0.15 + 0.3 * s, 0.03, 1.3}, 25 * std::sin(2 * kPi * s)), kTargetId});
                      return scene;
                  });
}

SequenceScript CupEasy(uint32_t seed, int frames) {
    const std::string name = "cup_easy";
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr cup = MakeCup(rng, RandomHue(rng, 40, 200));
    return Finish(name, "easy: a cup sliding slowly along the table", {"rigid", "small", "slow", "no_occlusion", "passive"},
                  frames, cup, [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene = StaticCameraScene(c);
                      scene.objects.push_back(
                          {cup, Pose({-0.25 + 0.4 * s, 0.35 - 0.065, 1.5 + 0.1 * std::sin(kPi * s)}, 30 * s), kTargetId});
                      return scene;
                  });
}

SequenceScript BoxEasy(uint32_t seed, int frames) {
    const std::string name = "box_easy";
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr box = MakeCarton(rng, RandomHue(rng), {0.18f, 0.25f, 0.07f});
    return Finish(name, "easy: a carton held up and moved slowly sideways, turning a little",
                  {"rigid", "large", "slow", "no_occlusion", "passive"}, frames, box, [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene = StaticCameraScene(c);
                      scene.objects.push_back(
                          {box, Pose({0.2 - 0.35 * s, 0.0 + 0.04 * std::sin(2 * kPi * s), 1.3}, 12 * std::sin(2 * kPi * s)),
                           kTargetId});
                      return scene;
                  });
}

SequenceScript BallHandheld(uint32_t seed, int frames) {
    const std::string name = "ball_handheld";
    Rng rng(NameSeed(seed, name));
    Context c{std::make_shared<std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr ball = MakeBall(rng, {40, 160, 70}, {235, 235, 235}, 0.07f);
    MeshPtr arm = MakeOccluder(rng, {0.09f, 0.6f, 0.09f});
    std::normal_distribution<double> shake(0.0, 1.0);
    auto jitter = std::make_shared<std::vector<Eigen::Vector3d>>();
    for (int k = 0; k < frames; ++k) jitter->push_back({shake(rng), shake(rng), shake(rng)});
    return Finish(name, "shaky hand-held camera (fast apparent motion) following a rolling ball, an arm passes in front",
                  {"rigid", "small", "fast", "occlusion", "active"}, frames, ball, [=](int i) {
                      const double s = static_cast<double>(i) / (frames - 1);
                      FrameScene scene;
                      scene.objects = *c.room;
                      const Eigen::Vector3d ball_pos(-0.5 + 1.0 * s, 0.35 - 0.07, 1.7 + 0.3 * std::sin(kPi * s));
                      // Rolling: rotation about z by distance / radius.
                      scene.objects.push_back({ball, Pose(ball_pos, 0, 0, -(1.0 * s) / 0.07 * 180 / kPi), kTargetId});
                      const Eigen::Vector3d& j = (*jitter)[i];
                      const Eigen::Vector3d eye(0.3 * s - 0.15 + 0.012 * j.x(), -0.1 + 0.012 * j.y(), 0.2 + 0.01 * j.z());
                      const Eigen::Vector3d aim = ball_pos + Eigen::Vector3d(0.1 * j.y(), 0.08 * j.x(), 0);
                      scene.camera = LookAt(eye, aim, c.scale);
                      const double arm_x = 0.9 - 1.6 * s;  // the arm sweeps right to left at 1.1 m
                      scene.objects.push_back({arm, Pose({arm_x, 0.0, 1.1}, 0, 0, 20), kOccluderId});
                      return scene;
                  });
}

}  // namespace

std::vector<std::string> SuiteNames() { return {"default", "smoke"}; }

std::vector<SequenceScript> MakeSuite(const std::string& suite, uint32_t seed) {
    if (suite == "default")
        return {BookTurn(seed, 1.0, 120, "book_turn"),
                BoxOutOfPlane(seed, 110),
                CupOcclusion(seed, 1.0, 110, "cup_occlusion"),
                BookOutOfView(seed, 120),
                BoxDepthScale(seed, 120),
                BallFast(seed, 100),
                CupDistractor(seed, 110),
                BoxMovingCamera(seed, 1.0, 120, "box_moving_camera"),
                BookIllumination(seed, 110),
                CupEasy(seed, 100),
                BoxEasy(seed, 100),
                BallHandheld(seed, 100)};
    if (suite == "smoke")
        return {BookTurn(seed, 0.5, 24, "smoke_turn"), CupOcclusion(seed, 0.5, 30, "smoke_occlusion"),
                BoxMovingCamera(seed, 0.5, 16, "smoke_camera")};
    std::string known;
    for (const std::string& name : SuiteNames()) known += (known.empty() ? "" : ", ") + name;
    throw harness::Error("synth: unknown suite '" + suite + "' (known: " + known + ")");
}

Eigen::Isometry3d TargetCameraFromObject(const FrameScene& scene) {
    for (const SceneObject& object : scene.objects)
        if (object.id == kTargetId) return scene.camera.camera_from_world * object.world_from_object;
    throw harness::Error("synth: the scene has no target");
}

}  // namespace rgbdbench::synth
