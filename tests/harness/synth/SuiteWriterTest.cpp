// The rendered benchmark's promises: exact ground truth from the masks, NaN below the visibility
// threshold, depth that round-trips through the PTB loader, byte-identical output per seed, and
// poses and K that reproduce the masks.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "SynthFixture.h"
#include "TestData.h"
#include "harness/dataset/Dataset.h"
#include "harness/dataset/FrameLoader.h"
#include "harness/synth/Rasterizer.h"

namespace rgbdbench::synth {
namespace {

namespace fs = std::filesystem;
using testing::ExactSmokeSuiteDir;
using testing::SmokeSuiteDir;

std::vector<harness::Sequence> LoadSuite(const fs::path& dir, harness::DepthSource depth) {
    harness::DatasetOptions options;
    options.path = dir;
    options.depth = depth;
    return harness::LoadDataset(options);
}

TEST(SynthSuite, LoadsThroughThePtbLoaderWithCategoriesAndIntrinsics) {
    const auto sequences = LoadSuite(SmokeSuiteDir(), harness::DepthSource::kAuto);
    const auto scripts = MakeSuite("smoke", 1);
    ASSERT_EQ(sequences.size(), scripts.size());
    for (const harness::Sequence& s : sequences) {
        SCOPED_TRACE(s.name);
        EXPECT_EQ(s.dataset, "ptb");
        EXPECT_EQ(s.depth_encoding, harness::DepthEncoding::kPtbBitRotated);
        ASSERT_TRUE(s.HasGroundTruth());
        EXPECT_FALSE(s.categories.empty());
        EXPECT_NEAR(s.intrinsics.fx, 575.8157496 / 2, 1e-6);
        EXPECT_NEAR(s.intrinsics.cx, 159.5, 1e-9);
        const cv::Mat rgb = harness::FrameLoader(s).Load(0).rgb;
        EXPECT_EQ(rgb.cols, 320);
        EXPECT_EQ(rgb.rows, 240);
    }
}

TEST(SynthSuite, GroundTruthBoxIsTheBoundingBoxOfTheVisibleMask) {
    int visible_frames = 0;
    for (const harness::Sequence& s : LoadSuite(SmokeSuiteDir(), harness::DepthSource::kAuto)) {
        SCOPED_TRACE(s.name);
        for (int i = 0; i < s.FrameCount(); ++i) {
            const cv::Mat mask = testing::ReadMask(s.root, i);
            ASSERT_EQ(mask.type(), CV_8UC1);
            if (!s.ground_truth[i]) continue;
            ++visible_frames;
            const cv::Rect r = cv::boundingRect(mask);
            EXPECT_EQ(s.ground_truth[i]->x, r.x) << "frame " << i + 1;
            EXPECT_EQ(s.ground_truth[i]->y, r.y) << "frame " << i + 1;
            EXPECT_EQ(s.ground_truth[i]->w, r.width) << "frame " << i + 1;
            EXPECT_EQ(s.ground_truth[i]->h, r.height) << "frame " << i + 1;
        }
        EXPECT_EQ(s.init_box.x, s.ground_truth[0]->x);
        EXPECT_EQ(s.init_box.w, s.ground_truth[0]->w);
    }
    EXPECT_GT(visible_frames, 50);
}

TEST(SynthSuite, VisibilityBelowTheThresholdGivesNaN) {
    const SynthParams params;
    int absent = 0, partly = 0;
    for (const harness::Sequence& s : LoadSuite(SmokeSuiteDir(), harness::DepthSource::kAuto)) {
        SCOPED_TRACE(s.name);
        const std::vector<double> visibility = testing::ReadVisibility(s.root);
        ASSERT_EQ(static_cast<int>(visibility.size()), s.FrameCount());
        for (int i = 0; i < s.FrameCount(); ++i) {
            const int pixels = cv::countNonZero(testing::ReadMask(s.root, i));
            const bool visible =
                visibility[i] >= params.visibility_threshold && pixels >= params.min_visible_px;
            EXPECT_EQ(s.ground_truth[i].has_value(), visible)
                << "frame " << i + 1 << " visibility " << visibility[i];
            if (!visible) ++absent;
            if (visible && visibility[i] < 0.9) ++partly;
            EXPECT_GE(visibility[i], 0.0);
            EXPECT_LE(visibility[i], 1.0 + 1e-9);
        }
    }
    // The smoke occlusion sequence hides its target completely and partly for a while.
    EXPECT_GE(absent, 3);
    EXPECT_GE(partly, 2);
}

TEST(SynthSuite, DepthRoundTripsThroughThePtbLoaderWithinQuantisation) {
    const auto scripts = MakeSuite("smoke", 1);
    const auto sequences = LoadSuite(ExactSmokeSuiteDir(), harness::DepthSource::kRaw);
    ASSERT_EQ(sequences.size(), scripts.size());
    for (size_t k = 0; k < scripts.size(); ++k) {
        SCOPED_TRACE(scripts[k].name);
        const auto loaded_sequence =
            std::find_if(sequences.begin(), sequences.end(),
                         [&](const harness::Sequence& s) { return s.name == scripts[k].name; });
        ASSERT_NE(loaded_sequence, sequences.end());
        harness::FrameLoader loader(*loaded_sequence);
        for (int i : {0, scripts[k].frame_count / 2, scripts[k].frame_count - 1}) {
            const cv::Mat loaded = loader.Load(i).depth;
            const RenderedFrame truth = RenderScene(scripts[k].frame_at(i));
            ASSERT_EQ(loaded.type(), CV_16UC1);
            ASSERT_EQ(loaded.size(), truth.depth_m.size());
            double worst = 0;
            int surfaces = 0;
            for (int y = 0; y < loaded.rows; ++y)
                for (int x = 0; x < loaded.cols; ++x) {
                    const double z_mm = truth.depth_m.at<float>(y, x) * 1000.0;
                    const int mm = loaded.at<uint16_t>(y, x);
                    if (z_mm <= 0) {
                        EXPECT_EQ(mm, 0);
                        continue;
                    }
                    ++surfaces;
                    worst = std::max(worst, std::abs(mm - z_mm));
                }
            EXPECT_LE(worst, 0.5 + 1e-3) << "frame " << i + 1;
            EXPECT_EQ(surfaces, loaded.rows * loaded.cols);  // the room is closed
        }
    }
}

TEST(SynthSuite, SensorModelLeavesHolesAndNoiseButKeepsTheScale) {
    const auto noisy = LoadSuite(SmokeSuiteDir(), harness::DepthSource::kRaw);
    const auto exact = LoadSuite(ExactSmokeSuiteDir(), harness::DepthSource::kRaw);
    const cv::Mat a = harness::FrameLoader(noisy[0]).Load(0).depth;
    const cv::Mat b = harness::FrameLoader(exact[0]).Load(0).depth;
    const int holes = a.rows * a.cols - cv::countNonZero(a);
    EXPECT_GT(holes, 100);  // edges and dropouts
    EXPECT_LT(holes, a.rows * a.cols / 5);
    cv::Mat valid = (a > 0) & (b > 0), diff;
    cv::absdiff(a, b, diff);
    const cv::Scalar mean_diff = cv::mean(diff, valid);
    EXPECT_GT(mean_diff[0], 0.5);   // there is noise
    EXPECT_LT(mean_diff[0], 20.0);  // of a few mm
}

std::map<std::string, std::string> ReadTree(const fs::path& root) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file()) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        files[fs::relative(entry.path(), root).string()] =
            std::string(std::istreambuf_iterator<char>(in), {});
    }
    return files;
}

TEST(SynthSuite, SameSeedGivesByteIdenticalOutputAndAnotherSeedDoesNot) {
    testing::TemporaryFolder tmp("synth-seed");
    const SynthParams params;
    const std::vector<SequenceScript> scripts = MakeSuite("smoke", params.seed);
    const SequenceScript& script = scripts[1];  // smoke_occlusion: occluder, NaN rows
    WriteSyntheticSequence(script, tmp.Path() / "again", params);
    const auto first = ReadTree(SmokeSuiteDir() / script.name);
    const auto second = ReadTree(tmp.Path() / "again");
    ASSERT_EQ(first.size(), second.size());
    ASSERT_GT(first.size(), 3u * script.frame_count);
    for (const auto& [name, content] : first) {
        ASSERT_TRUE(second.count(name)) << name;
        EXPECT_TRUE(second.at(name) == content) << name << " differs";
    }
    SynthParams other_seed;
    other_seed.seed = 2;
    WriteSyntheticSequence(MakeSuite("smoke", 2)[1], tmp.Path() / "seed2", other_seed);
    const auto other = ReadTree(tmp.Path() / "seed2");
    const std::string rgb = "rgb/r-1000000-1.png";
    ASSERT_TRUE(other.count(rgb));
    EXPECT_FALSE(other.at(rgb) == first.at(rgb));
}

// The pixels whose centre falls inside a projected triangle (written here independently of the
// renderer: only the stored pose and K are shared).
cv::Mat ProjectMesh(const Mesh& mesh, const Eigen::Isometry3d& camera_from_object, double fx,
                    double fy, double cx, double cy, cv::Size size) {
    cv::Mat projected(size, CV_8UC1, cv::Scalar(0));
    for (const Triangle& t : mesh.triangles) {
        Eigen::Vector2d q[3];
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d p =
                camera_from_object * mesh.positions[t.vertices[k]].cast<double>();
            EXPECT_GT(p.z(), 0.1);
            q[k] = {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
        }
        const double area =
            (q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x();
        if (std::abs(area) < 1e-12) continue;
        const int x0 =
            std::max(0, static_cast<int>(std::floor(std::min({q[0].x(), q[1].x(), q[2].x()}))));
        const int x1 = std::min(
            size.width - 1, static_cast<int>(std::ceil(std::max({q[0].x(), q[1].x(), q[2].x()}))));
        const int y0 =
            std::max(0, static_cast<int>(std::floor(std::min({q[0].y(), q[1].y(), q[2].y()}))));
        const int y1 = std::min(
            size.height - 1, static_cast<int>(std::ceil(std::max({q[0].y(), q[1].y(), q[2].y()}))));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                bool inside = true;
                for (int k = 0; k < 3 && inside; ++k) {
                    const Eigen::Vector2d a = q[k], b = q[(k + 1) % 3];
                    const double edge =
                        (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
                    inside = edge * area >= 0;
                }
                if (inside) projected.at<uint8_t>(y, x) = 255;
            }
    }
    return projected;
}

// Projects the target's mesh with the stored pose and K: the silhouette must be the mask where
// the target is fully visible, and contain it where it is partly hidden.
TEST(SynthSuite, StoredPosesAndIntrinsicsReproduceTheMasks) {
    const auto scripts = MakeSuite("smoke", 1);
    int compared = 0;
    for (const SequenceScript& script : scripts) {
        SCOPED_TRACE(script.name);
        const fs::path dir = SmokeSuiteDir() / script.name;
        nlohmann::json frames;
        std::ifstream(dir / "frames.json") >> frames;
        const double fx = frames["K"][0][0], fy = frames["K"][1][1];
        const double cx = frames["K"][0][2], cy = frames["K"][1][2];
        const auto poses = testing::ReadPoses(dir);
        const auto visibility = testing::ReadVisibility(dir);
        ASSERT_EQ(static_cast<int>(poses.size()), script.frame_count);
        for (int i = 0; i < script.frame_count; ++i) {
            const cv::Mat mask = testing::ReadMask(dir, i);
            const cv::Mat projected =
                ProjectMesh(*script.target_mesh, poses[i], fx, fy, cx, cy, mask.size());
            const int both = cv::countNonZero(projected & mask);
            const int either = cv::countNonZero(projected | mask);
            if (visibility[i] > 0.999) {
                ASSERT_GT(either, 0);
                EXPECT_GT(static_cast<double>(both) / either, 0.98) << "frame " << i + 1;
                ++compared;
            } else {
                // Hidden parts are missing from the mask, never extra pixels.
                EXPECT_GE(both, cv::countNonZero(mask) * 0.98) << "frame " << i + 1;
            }
        }
    }
    EXPECT_GT(compared, 30);
}

}  // namespace
}  // namespace rgbdbench::synth
