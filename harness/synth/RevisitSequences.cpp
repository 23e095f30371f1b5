#include "harness/synth/RevisitSequences.h"

#include <cmath>
#include <memory>

#include "harness/synth/Primitives.h"
#include "harness/synth/Props.h"

namespace rgbdbench::synth {

namespace {

double Lerp(double a, double b, double t) { return a + (b - a) * t; }

// Where s lies in [from, to], clamped to [0, 1].
double Phase(double s, double from, double to) {
    return std::clamp((s - from) / (to - from), 0.0, 1.0);
}

ScriptContext RoomContext(Rng& rng, bool all_around = false) {
    return {std::make_shared<const std::vector<SceneObject>>(all_around ? MakeRoomAllAround(rng)
                                                                        : MakeRoom(rng)),
            1.0};
}

}  // namespace

SequenceScript ToyTurntable(uint32_t seed, int frames) {
    const std::string name = "toy_turntable";
    Rng rng(NameSeed(seed, name));
    const ScriptContext c = RoomContext(rng);
    MeshPtr toy = MakeToy(rng);
    const Material disc_top =
        Textured(MakeStripeTexture(128, 16, 90, RandomHue(rng), RandomHue(rng)));
    MeshPtr disc = Share(MakeCylinder(0.14f, 0.024f, Plain(0.2, 0.2, 0.22), disc_top));
    constexpr double kToyHalfHeight = 0.1425, kDiscHeight = 0.024;
    return MakeScript(
        name,
        "a toy robot on a turntable turns 360 deg and stays on its first view for the last 30%",
        {"rigid", "large", "slow", "no_occlusion", "passive"}, frames, toy, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene = StaticCameraScene(c);
            const double yaw =
                s < 0.15 ? 6 * std::sin(2 * kPi * s / 0.15) : 360 * Smooth(Phase(s, 0.15, 0.7));
            const double x = -0.04 + 0.08 * s;
            const double table = 0.35;
            scene.objects.push_back({disc, Pose({x, table - kDiscHeight / 2, 1.5}, yaw), 0});
            scene.objects.push_back(
                {toy, Pose({x, table - kDiscHeight - kToyHalfHeight, 1.5}, yaw), kTargetId});
            return scene;
        });
}

SequenceScript CartonOrbit(uint32_t seed, int frames) {
    const std::string name = "carton_orbit";
    Rng rng(NameSeed(seed, name));
    const ScriptContext c = RoomContext(rng, true);
    MeshPtr carton = MakeCarton(rng, RandomHue(rng), {0.2f, 0.3f, 0.1f});
    return MakeScript(
        name,
        "the camera orbits 360 deg around a carton on the table (with a dolly) and is back on the "
        "first view for the last 12%",
        {"rigid", "large", "slow", "no_occlusion", "active"}, frames, carton, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene;
            scene.objects = *c.room;
            const Eigen::Vector3d object(0.05, 0.35 - 0.15, 1.9);
            const double angle = Rad(360 * Smooth(Phase(s, 0.08, 0.88)));
            const double radius = 1.15 + 0.15 * std::sin(2 * kPi * s);
            const Eigen::Vector3d eye =
                object + Eigen::Vector3d(-radius * std::sin(angle),
                                         -0.45 + 0.05 * std::sin(4 * kPi * s),
                                         -radius * std::cos(angle));
            const Eigen::Vector3d aim = object + Eigen::Vector3d(0.06 * std::sin(3 * kPi * s),
                                                                 0.03 * std::cos(2 * kPi * s), 0);
            scene.camera = LookAt(eye, aim, c.scale);
            scene.objects.push_back({carton, Pose(object, 15), kTargetId});
            return scene;
        });
}

SequenceScript KettleRevisit(uint32_t seed, int frames) {
    const std::string name = "kettle_revisit";
    Rng rng(NameSeed(seed, name));
    const ScriptContext c = RoomContext(rng);
    MeshPtr kettle = MakeKettle(rng, RandomHue(rng, 50, 210));
    MeshPtr arm = MakeOccluder(rng, {0.08f, 0.6f, 0.08f});
    MeshPtr folder = MakeOccluder(rng, {0.36f, 0.46f, 0.02f});
    MeshPtr person = MakeOccluder(rng, {0.5f, 0.9f, 0.14f});
    constexpr double kBaseY = 0.35 - 0.095;  // the kettle's base stands on the table
    return MakeScript(
        name,
        "a kettle turns its back, is hidden by a person while it turns back, and re-appears with "
        "the front seen 100 frames before; two more full occlusions, one partial",
        {"rigid", "large", "slow", "occlusion", "passive"}, frames, kettle, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene = StaticCameraScene(c);
            double yaw;
            if (s < 0.2) yaw = 10 * std::sin(2 * kPi * s / 0.2);  // front, wobbling
            else if (s < 0.5)
                yaw = 180 * Smooth(Phase(s, 0.2, 0.33)) +
                      8 * std::sin(2 * kPi * Phase(s, 0.33, 0.5));  // back
            else
                yaw = 180 + 180 * Smooth(Phase(s, 0.53, 0.62)) +
                      12 * std::sin(2 * kPi * Phase(s, 0.66, 1.0));
            const Eigen::Vector3d kettle_at(-0.3 + 0.55 * s + 0.04 * std::sin(5 * kPi * s), kBaseY,
                                            1.55 + 0.1 * std::sin(2 * kPi * s));
            scene.objects.push_back({kettle, Pose(kettle_at, yaw), kTargetId});
            // In front of the kettle at depth z: the x that hides its centre from the camera.
            auto in_front = [&](double z) { return kettle_at.x() * z / kettle_at.z(); };
            // An arm sweeps across (partial occlusion), right to left.
            if (s > 0.08 && s < 0.2)
                scene.objects.push_back(
                    {arm, Pose({Lerp(0.6, -0.6, Phase(s, 0.08, 0.2)), 0.02, 1.0}, 0, 0, 15),
                     kOccluderId});
            // Folders carried past quickly (full occlusions), left to right, then right to left.
            for (const auto& [from, to, dir] :
                 {std::tuple{0.36, 0.46, 1.0}, std::tuple{0.8, 0.9, -1.0}})
                if (s > from && s < to)
                    scene.objects.push_back(
                        {folder,
                         Pose({in_front(0.95) + dir * Lerp(-0.55, 0.55, Phase(s, from, to)), 0.13,
                               0.95}),
                         kOccluderId});
            // A person steps in front, stays while the kettle turns back, steps away.
            if (s > 0.46 && s < 0.7) {
                double x = in_front(1.05);
                if (s < 0.53) x += Lerp(-1.0, 0.0, Smooth(Phase(s, 0.46, 0.53)));
                if (s > 0.63) x += Lerp(0.0, 1.0, Smooth(Phase(s, 0.63, 0.7)));
                scene.objects.push_back({person, Pose({x, 0.05, 1.05}, 5), kOccluderId});
            }
            return scene;
        });
}

SequenceScript MugOcclusions(uint32_t seed, int frames) {
    const std::string name = "mug_occlusions";
    Rng rng(NameSeed(seed, name));
    const ScriptContext c = RoomContext(rng);
    MeshPtr mug = MakeMug(rng, RandomHue(rng, 40, 220), 0.06f, 0.12f);
    MeshPtr carton = MakeCarton(rng, RandomHue(rng), {0.26f, 0.32f, 0.07f});
    MeshPtr bottle = MakeBottle(rng, RandomHue(rng, 30, 160));
    MeshPtr person = MakeOccluder(rng, {0.45f, 0.9f, 0.14f});
    constexpr double kTable = 0.35;
    return MakeScript(
        name,
        "a mug pushed back and forth behind a standing carton (a full occlusion at every pass) and "
        "a bottle, turning its handle round; a person walks past",
        {"rigid", "small", "slow", "occlusion", "passive"}, frames, mug, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene = StaticCameraScene(c);
            const double x = -0.4 * std::cos(4 * kPi * s);
            scene.objects.push_back({mug,
                                     Pose({x, kTable - 0.06, 1.62 + 0.04 * std::sin(6 * kPi * s)},
                                          200 * s + 30 * std::sin(4 * kPi * s)),
                                     kTargetId});
            scene.objects.push_back({carton, Pose({0.05, kTable - 0.16, 1.38}, -8), kOccluderId});
            scene.objects.push_back({bottle, Pose({-0.2, kTable - 0.151, 1.5}, 40), kOccluderId});
            if (s > 0.62 && s < 0.76)  // walks past at 1 m, left to right
                scene.objects.push_back(
                    {person, Pose({Lerp(-1.2, 1.2, Phase(s, 0.62, 0.76)), 0.0, 0.95}, 10),
                     kOccluderId});
            return scene;
        });
}

SequenceScript BottleTipping(uint32_t seed, int frames) {
    const std::string name = "bottle_tipping";
    Rng rng(NameSeed(seed, name));
    const ScriptContext c = RoomContext(rng);
    MeshPtr bottle = MakeBottle(rng, RandomHue(rng, 40, 200), 0.048f, 0.23f);
    constexpr double kHalfHeight = 0.166;  // (body + shoulder + neck + cap) / 2
    return MakeScript(
        name,
        "a bottle picked up at the far end of the table, tipped over to lying (aspect 1:3.5 to "
        "3.5:1) while brought 2.3x closer, spun and set upright",
        {"rigid", "small", "slow", "no_occlusion", "passive"}, frames, bottle, [=](int i) {
            const double s = static_cast<double>(i) / (frames - 1);
            FrameScene scene = StaticCameraScene(c);
            const Eigen::Vector3d standing(0.25, 0.35 - kHalfHeight, 2.2), held(-0.02, 0.0, 1.0),
                set_down(-0.15, 0.35 - kHalfHeight, 1.6);
            const double come = Smooth(Phase(s, 0.1, 0.4)), go = Smooth(Phase(s, 0.6, 0.88));
            Eigen::Vector3d at = standing + come * (held - standing) + go * (set_down - held);
            at.y() -= 0.08 * std::sin(kPi * Phase(s, 0.1, 0.4)) +
                      0.08 * std::sin(kPi * Phase(s, 0.6, 0.88));
            const double roll = 90 * come - 90 * go;                 // tipped over and back
            const double spin = 300 * Smooth(Phase(s, 0.38, 0.62));  // about its own axis
            const double pitch =
                35 * std::sin(kPi * Phase(s, 0.6, 0.88));  // top towards the camera
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translate(at);
            pose.rotate(Eigen::AngleAxisd(Rad(pitch), Eigen::Vector3d::UnitX()) *
                        Eigen::AngleAxisd(Rad(roll), Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(Rad(spin + 20), Eigen::Vector3d::UnitY()));
            scene.objects.push_back({bottle, pose, kTargetId});
            return scene;
        });
}

}  // namespace rgbdbench::synth
