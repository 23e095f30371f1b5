// What the rendered suite's scripts are built from: the room (walls, floor, table, clutter), the
// everyday objects that are tracked or pass in front (books, cartons, cups, mugs, bottles, a toy,
// a kettle, balls, boards), poses and cameras, and one random generator per sequence. Every
// object is a pure function of the generator's state, so a script is deterministic per seed.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "harness/synth/Suite.h"
#include "harness/synth/Texture.h"

namespace rgbdbench::synth {

constexpr double kPi = 3.14159265358979323846;
constexpr uint8_t kDistractorId = 2;  // an object like the target, never the target
constexpr uint8_t kOccluderId = 3;    // anything that passes or stands in front of the target

double Rad(double deg);

// world_from_object: translation, then yaw about y (vertical; y points down), pitch about x,
// roll about z.
Eigen::Isometry3d Pose(const Eigen::Vector3d& t, double yaw_deg = 0, double pitch_deg = 0,
                       double roll_deg = 0);

// Camera at eye looking at target, image "down" as close to world +y as possible; scale 1 is
// 640x480 with the Kinect v1 focal length.
PinholeCamera LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double scale);

// 0 at s <= 0, 1 at s >= 1, a half cosine in between (starts and stops without a jerk).
double Smooth(double s);

// The generator's seed for one sequence: the suite's seed mixed with the sequence's name.
uint32_t NameSeed(uint32_t seed, const std::string& name);

Material Textured(cv::Mat texture);
Material Plain(double r, double g, double b);
cv::Vec3b RandomHue(Rng& rng, int lo = 40, int hi = 210);
MeshPtr Share(Mesh mesh);

// A hardcover book, standing: width x height x thickness. Front cover faces -z (the camera).
MeshPtr MakeBook(Rng& rng, const cv::Vec3b& cover,
                 const Eigen::Vector3f& size_m = {0.21f, 0.28f, 0.035f});
// A printed carton (cereal/tea box); front (-z) and back (+z) carry different prints.
MeshPtr MakeCarton(Rng& rng, const cv::Vec3b& color, const Eigen::Vector3f& size_m);
// A cylinder with a printed band, no handle.
MeshPtr MakeCup(Rng& rng, const cv::Vec3b& color, float radius_m = 0.055f, float height_m = 0.13f);
// A checkered sphere.
MeshPtr MakeBall(const cv::Vec3b& a, const cv::Vec3b& b, float radius_m = 0.06f);
// A mug: a cylinder with a picture on its front (-z) half and a handle on its +x side, so that
// turning it changes both its look and its silhouette.
MeshPtr MakeMug(Rng& rng, const cv::Vec3b& color, float radius_m = 0.045f, float height_m = 0.1f);
// A bottle standing on its base: body, shoulder, neck and cap (height about 3.5x its width), a
// label around the front of the body.
MeshPtr MakeBottle(Rng& rng, const cv::Vec3b& color, float radius_m = 0.04f, float body_m = 0.2f);
// A toy robot, asymmetric from every side: body, head, one raised arm (+x), two legs and a
// backpack (+z). Front (-z) and back prints differ. About 0.3 m tall, origin at its centre.
MeshPtr MakeToy(Rng& rng);
// A kettle: a cylinder body with a printed front (-z), a spout on +x, a handle on -x and a lid.
MeshPtr MakeKettle(Rng& rng, const cv::Vec3b& color);
// A board passing in front (a hand-held folder, a person's arm or body...).
MeshPtr MakeOccluder(Rng& rng, const Eigen::Vector3f& size_m);

// Walls, floor, a table (top at y = 0.35, x in +-0.9, z from 1.3 to 2.5) and some clutter: every
// object has id 0. The camera of StaticCameraScene sees it from the front.
std::vector<SceneObject> MakeRoom(Rng& rng);
// MakeRoom plus a wall behind the usual camera position (z = -1.2) with a door, a cabinet and a
// picture, for cameras that turn all the way round.
std::vector<SceneObject> MakeRoomAllAround(Rng& rng);

// Everything a script's frame_at closure shares: the room and the image scale.
struct ScriptContext {
    std::shared_ptr<const std::vector<SceneObject>> room;
    double scale = 1.0;
};

// The room seen by the fixed camera standing at (0, -0.2, 0), looking at the table.
FrameScene StaticCameraScene(const ScriptContext& context);

SequenceScript MakeScript(std::string name, std::string tests, std::vector<std::string> categories,
                          int frames, MeshPtr target, std::function<FrameScene(int)> frame_at);

}  // namespace rgbdbench::synth
