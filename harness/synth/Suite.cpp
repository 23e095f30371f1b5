#include "harness/synth/Suite.h"

#include <cmath>
#include <memory>

#include "harness/common/Error.h"
#include "harness/synth/Props.h"
#include "harness/synth/RevisitSequences.h"
#include "harness/synth/Tempo.h"

namespace rgbdbench::synth {

namespace {

// --- The sequences -----------------------------------------------------------------------------

SequenceScript BookTurn(uint32_t seed, double scale, int frames, const std::string& name) {
    Rng rng(NameSeed(seed, name));
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), scale};
    MeshPtr book = MakeBook(rng, RandomHue(rng, 60, 200));
    return MakeScript(
        name, "a book turning 360 deg about its vertical axis: front, spine, back, pages, front",
        {"rigid", "large", "slow", "no_occlusion", "passive"}, frames, book, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene = StaticCameraScene(c);
            scene.objects.push_back(
                {book, Pose({0.05 * std::sin(2 * kPi * s), 0.05, 1.25}, 360.0 * s, 5, 0),
                 kTargetId});
            return scene;
        });
}

SequenceScript BoxOutOfPlane(uint32_t seed, int frames) {
    const std::string name = "box_out_of_plane";
    Rng rng(NameSeed(seed, name));
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr box = MakeCarton(rng, RandomHue(rng), {0.19f, 0.27f, 0.07f});
    return MakeScript(
        name,
        "out-of-plane rotation (pitch and yaw up to 65 deg) while translating across the table",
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
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), scale};
    MeshPtr cup = MakeCup(rng, RandomHue(rng, 30, 120));
    MeshPtr board = MakeOccluder(rng, {0.3f, 0.55f, 0.02f});
    return MakeScript(
        name, "full occlusion by a board passing in front, then re-appearance",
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
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr book = MakeBook(rng, RandomHue(rng, 60, 200), {0.17f, 0.24f, 0.03f});
    return MakeScript(
        name,
        "leaves the field of view to the right and comes back from the left, turned and tilted",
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
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr box = MakeCarton(rng, RandomHue(rng), {0.16f, 0.22f, 0.06f});
    return MakeScript(
        name, "scale change from depth: approaches from 3.1 m to 0.75 m and goes back (4x in size)",
        {"rigid", "large", "slow", "no_occlusion", "passive"}, frames, box, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene = StaticCameraScene(c);
            const double t = 0.5 - 0.5 * std::cos(2 * kPi * s);  // 0 -> 1 -> 0
            const double z = 3.1 - 2.35 * t;
            scene.objects.push_back(
                {box,
                 Pose({0.1 - 0.1 * t, 0.25 * z / 2.0 - 0.08 * t, z}, 15 * std::sin(2 * kPi * s)),
                 kTargetId});
            return scene;
        });
}

SequenceScript BallFast(uint32_t seed, int frames) {
    const std::string name = "ball_fast";
    Rng rng(NameSeed(seed, name));
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr ball = MakeBall({230, 200, 40}, {30, 60, 160});
    // Knots of a fast erratic path; linear between knots every 4 frames (20-60 px per frame).
    std::uniform_real_distribution<double> ux(-0.45, 0.45), uy(-0.25, 0.2);
    auto knots = std::make_shared<std::vector<Eigen::Vector2d>>();
    for (int k = 0; k <= frames / 4 + 1; ++k) knots->push_back({ux(rng), uy(rng)});
    (*knots)[0] = {0, 0};
    return MakeScript(name, "fast erratic motion: jumps of 20-60 px per frame and spin",
                      {"rigid", "small", "fast", "no_occlusion", "passive"}, frames, ball,
                      [=](int i) {
                          FrameScene scene = StaticCameraScene(c);
                          const int k = i / 4;
                          const double t = (i % 4) / 4.0;
                          const Eigen::Vector2d p = (1 - t) * (*knots)[k] + t * (*knots)[k + 1];
                          scene.objects.push_back(
                              {ball, Pose({p.x(), p.y(), 1.2}, 25.0 * i, 13.0 * i), kTargetId});
                          return scene;
                      });
}

SequenceScript CupDistractor(uint32_t seed, int frames) {
    const std::string name = "cup_distractor";
    Rng rng(NameSeed(seed, name));
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    const cv::Vec3b red(190, 35, 30);
    Rng twin_seed(rng());
    MeshPtr cup = MakeCup(rng, red);
    MeshPtr twin = MakeCup(twin_seed, red);  // same colour, its own print
    return MakeScript(
        name,
        "a cup of the same colour at another depth crosses behind, then in front of the target",
        {"rigid", "small", "slow", "occlusion", "passive"}, frames, cup, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene = StaticCameraScene(c);
            const double target_x = -0.15 + 0.3 * Smooth(s);
            scene.objects.push_back({cup, Pose({target_x, 0.35 - 0.065, 1.6}, -60 * s), kTargetId});
            // The twin is hand-held: behind (2.1 m) moving right to left, then in front (1.1 m).
            Eigen::Vector3d twin_pos;
            if (s < 0.5) twin_pos = {0.45 - 1.2 * s * 2 * 0.75, 0.2, 2.1};
            else twin_pos = {-0.35 + 0.8 * (s - 0.5) * 2, 0.17, 1.1};
            scene.objects.push_back({twin, Pose(twin_pos, 90 * s), kDistractorId});
            return scene;
        });
}

SequenceScript BoxMovingCamera(uint32_t seed, double scale, int frames, const std::string& name) {
    Rng rng(NameSeed(seed, name));
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), scale};
    MeshPtr box = MakeCarton(rng, RandomHue(rng), {0.2f, 0.3f, 0.1f});
    return MakeScript(
        name, "static object, moving camera: orbit of +-30 deg with a dolly in and a pan",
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
            const Eigen::Vector3d aim =
                object + Eigen::Vector3d(0.15 * std::sin(3 * kPi * s), 0, 0);
            scene.camera = LookAt(eye, aim, c.scale);
            scene.objects.push_back({box, Pose(object, 20), kTargetId});
            return scene;
        });
}

SequenceScript BookIllumination(uint32_t seed, int frames) {
    const std::string name = "book_illumination";
    Rng rng(NameSeed(seed, name));
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr book = MakeBook(rng, RandomHue(rng, 80, 220));
    return MakeScript(
        name, "illumination change: the light dims to 20%, swings from left to right and warms up",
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
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr cup = MakeCup(rng, RandomHue(rng, 40, 200));
    return MakeScript(
        name, "easy: a cup sliding slowly along the table",
        {"rigid", "small", "slow", "no_occlusion", "passive"}, frames, cup, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene = StaticCameraScene(c);
            scene.objects.push_back(
                {cup, Pose({-0.25 + 0.4 * s, 0.35 - 0.065, 1.5 + 0.1 * std::sin(kPi * s)}, 30 * s),
                 kTargetId});
            return scene;
        });
}

SequenceScript BoxEasy(uint32_t seed, int frames) {
    const std::string name = "box_easy";
    Rng rng(NameSeed(seed, name));
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr box = MakeCarton(rng, RandomHue(rng), {0.18f, 0.25f, 0.07f});
    return MakeScript(
        name, "easy: a carton held up and moved slowly sideways, turning a little",
        {"rigid", "large", "slow", "no_occlusion", "passive"}, frames, box, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene = StaticCameraScene(c);
            scene.objects.push_back({box,
                                     Pose({0.2 - 0.35 * s, 0.0 + 0.04 * std::sin(2 * kPi * s), 1.3},
                                          12 * std::sin(2 * kPi * s)),
                                     kTargetId});
            return scene;
        });
}

SequenceScript BallHandheld(uint32_t seed, int frames) {
    const std::string name = "ball_handheld";
    Rng rng(NameSeed(seed, name));
    ScriptContext c{std::make_shared<const std::vector<SceneObject>>(MakeRoom(rng)), 1.0};
    MeshPtr ball = MakeBall({40, 160, 70}, {235, 235, 235}, 0.07f);
    MeshPtr arm = MakeOccluder(rng, {0.09f, 0.6f, 0.09f});
    std::normal_distribution<double> shake(0.0, 1.0);
    auto jitter = std::make_shared<std::vector<Eigen::Vector3d>>();
    for (int k = 0; k < frames; ++k) jitter->push_back({shake(rng), shake(rng), shake(rng)});
    return MakeScript(
        name,
        "shaky hand-held camera (fast apparent motion) following a rolling ball, an arm passes in "
        "front",
        {"rigid", "small", "fast", "occlusion", "active"}, frames, ball, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene;
            scene.objects = *c.room;
            const Eigen::Vector3d ball_pos(-0.5 + 1.0 * s, 0.35 - 0.07,
                                           1.7 + 0.3 * std::sin(kPi * s));
            // Rolling: rotation about z by distance / radius.
            scene.objects.push_back(
                {ball, Pose(ball_pos, 0, 0, -(1.0 * s) / 0.07 * 180 / kPi), kTargetId});
            const Eigen::Vector3d& j = (*jitter)[i];
            const Eigen::Vector3d eye(0.3 * s - 0.15 + 0.012 * j.x(), -0.1 + 0.012 * j.y(),
                                      0.2 + 0.01 * j.z());
            const Eigen::Vector3d aim = ball_pos + Eigen::Vector3d(0.1 * j.y(), 0.08 * j.x(), 0);
            scene.camera = LookAt(eye, aim, c.scale);
            const double arm_x = 0.9 - 1.6 * s;  // the arm sweeps right to left at 1.1 m
            scene.objects.push_back({arm, Pose({arm_x, 0.0, 1.1}, 0, 0, 20), kOccluderId});
            return scene;
        });
}

// The default suite's 17 scripts with every frame count divided by `tempo`. Every script but
// ball_fast places its motion by the fraction of the sequence elapsed, so a tempo above 1 plays
// the same motion faster in fewer frames; ball_fast's motion is set per frame (a new knot every
// four frames), so only its length changes, and ball_handheld's camera shake is drawn per frame.
std::vector<SequenceScript> DefaultScripts(uint32_t seed, double tempo) {
    const auto n = [tempo](int frames) { return static_cast<int>(std::lround(frames / tempo)); };
    return {BookTurn(seed, 1.0, n(120), "book_turn"),
            BoxOutOfPlane(seed, n(110)),
            CupOcclusion(seed, 1.0, n(110), "cup_occlusion"),
            BookOutOfView(seed, n(120)),
            BoxDepthScale(seed, n(120)),
            BallFast(seed, n(100)),
            CupDistractor(seed, n(110)),
            BoxMovingCamera(seed, 1.0, n(120), "box_moving_camera"),
            BookIllumination(seed, n(110)),
            CupEasy(seed, n(100)),
            BoxEasy(seed, n(100)),
            BallHandheld(seed, n(100)),
            ToyTurntable(seed, n(200)),
            CartonOrbit(seed, n(240)),
            KettleRevisit(seed, n(300)),
            MugOcclusions(seed, n(360)),
            BottleTipping(seed, n(180))};
}

// The default suite's scripts at an uneven tempo (Tempo.h): each is built kUnevenSubsteps times
// finer and shown at its own seeded sequence of frames. ball_fast, whose motion is set per
// frame, is the default's.
std::vector<SequenceScript> UnevenScripts(uint32_t seed) {
    std::vector<SequenceScript> normal = DefaultScripts(seed, 1.0);
    std::vector<SequenceScript> fine = DefaultScripts(seed, 1.0 / kUnevenSubsteps);
    std::vector<SequenceScript> out;
    for (size_t k = 0; k < normal.size(); ++k) {
        if (normal[k].name == "ball_fast") {
            out.push_back(std::move(normal[k]));
            continue;
        }
        std::vector<int> frames =
            UnevenSourceFrames(seed, normal[k].name, normal[k].frame_count, fine[k].frame_count);
        out.push_back(Retimed(std::move(fine[k]), std::move(frames)));
    }
    return out;
}

}  // namespace

std::vector<std::string> SuiteNames() { return {"default", "brisk", "uneven", "smoke"}; }

std::vector<SequenceScript> MakeSuite(const std::string& suite, uint32_t seed) {
    if (suite == "default") return DefaultScripts(seed, 1.0);
    if (suite == "brisk") return DefaultScripts(seed, kBriskTempo);
    if (suite == "uneven") return UnevenScripts(seed);
    if (suite == "smoke")
        return {BookTurn(seed, 0.5, 24, "smoke_turn"),
                CupOcclusion(seed, 0.5, 30, "smoke_occlusion"),
                BoxMovingCamera(seed, 0.5, 16, "smoke_camera")};
    std::string known;
    for (const std::string& name : SuiteNames()) known += (known.empty() ? "" : ", ") + name;
    throw harness::Error("synth: unknown suite '" + suite + "' (known: " + known + ")");
}

Eigen::Isometry3d TargetCameraFromObject(const FrameScene& scene) {
    for (const SceneObject& object : scene.objects)
        if (object.id == kTargetId)
            return scene.camera.camera_from_world * object.world_from_object;
    throw harness::Error("synth: the scene has no target");
}

}  // namespace rgbdbench::synth
