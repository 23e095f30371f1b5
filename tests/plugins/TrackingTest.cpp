// Property tests on synthetic sequences: the trackers follow a textured square moving by a known
// shift; they report absent (confidence 0 for OpenCV's) when OpenCV's own loss test fires; the
// example reports absent while the target is hidden and finds it again.
#include <gtest/gtest.h>

#include <string>

#include "PluginLibrary.h"
#include "PluginPaths.h"
#include "SyntheticSequence.h"

namespace rgbdbench::tests {
namespace {

struct TrackerCase {
    const char* plugin_path;
    const char* type;
    cv::Point shift_px_per_frame;
};

void PrintTo(const TrackerCase& c, std::ostream* os) { *os << c.type; }

class FollowsMovingSquare : public ::testing::TestWithParam<TrackerCase> {};

// On every frame after the first: present, and IoU > 0.5 or centre error < 3 px.
TEST_P(FollowsMovingSquare, EveryFrame) {
    MovingSquareOptions options;
    options.shift_px_per_frame = GetParam().shift_px_per_frame;
    const SyntheticSequence sequence(options);
    const PluginLibrary plugin(GetParam().plugin_path);
    TrackerInstance tracker(plugin.Table(), GetParam().type, "{}");
    ASSERT_TRUE(tracker.Created()) << tracker.CreateError();
    ASSERT_EQ(tracker.Init(sequence.Frame(0), sequence.Truth(0)), RGBDBENCH_OK)
        << tracker.LastError();
    for (int i = 1; i < sequence.FrameCount(); ++i) {
        RgbdbenchResult result{};
        ASSERT_EQ(tracker.Update(sequence.Frame(i), result), RGBDBENCH_OK) << tracker.LastError();
        const RgbdbenchBox& truth = sequence.Truth(i);
        ASSERT_TRUE(result.present) << "frame " << i;
        const double iou = IntersectionOverUnion(result.box, truth);
        const double centre_error = CentreError(result.box, truth);
        EXPECT_TRUE(iou > 0.5 || centre_error < 3.0)
            << "frame " << i << ": box (" << result.box.x << ", " << result.box.y << ", "
            << result.box.w << ", " << result.box.h << "), truth (" << truth.x << ", " << truth.y
            << "), IoU " << iou << ", centre error " << centre_error << " px";
    }
}

// MOSSE searches only inside its own box (no padding) and OpenCV's version gives up at a
// peak-to-sidelobe ratio of 5.7: on this texture it loses a 48 px square moving (4, 2) px per
// frame from the first update, so it gets the gentler (2, 1).
INSTANTIATE_TEST_SUITE_P(Trackers, FollowsMovingSquare,
                         ::testing::Values(TrackerCase{kOpenCvPluginPath, "csrt", {4, 2}},
                                           TrackerCase{kOpenCvPluginPath, "kcf", {4, 2}},
                                           TrackerCase{kOpenCvPluginPath, "mosse", {2, 1}},
                                           TrackerCase{
                                               kExamplePluginPath, "template_matcher", {4, 2}}),
                         [](const auto& info) { return std::string(info.param.type); });

// A slow sequence every tracker follows (see FollowsMovingSquare for how fast each can go).
SyntheticSequence SlowSequence() {
    MovingSquareOptions options;
    options.shift_px_per_frame = {2, 1};
    return SyntheticSequence(options);
}

// A loss threshold no response can reach makes OpenCV's update() return false on every frame:
// then the result is absent with confidence 0, and the threshold from JSON reached OpenCV.
TEST(OpenCvTrackers, ReportAbsentWithZeroConfidenceWhenOpenCvLosesTheTarget) {
    const SyntheticSequence sequence{MovingSquareOptions{}};
    const PluginLibrary plugin(kOpenCvPluginPath);
    for (const auto& [type, parameters] : {std::pair{"csrt", R"({"psr_threshold": 1e30})"},
                                           std::pair{"kcf", R"({"detect_thresh": 1e30})"}}) {
        SCOPED_TRACE(type);
        TrackerInstance tracker(plugin.Table(), type, parameters);
        ASSERT_TRUE(tracker.Created()) << tracker.CreateError();
        ASSERT_EQ(tracker.Init(sequence.Frame(0), sequence.Truth(0)), RGBDBENCH_OK);
        for (int i = 1; i < 4; ++i) {
            RgbdbenchResult result{};
            result.confidence = 42.0;
            ASSERT_EQ(tracker.Update(sequence.Frame(i), result), RGBDBENCH_OK);
            EXPECT_FALSE(result.present) << "frame " << i;
            EXPECT_EQ(result.confidence, 0.0) << "frame " << i;
        }
    }
}

// While the square is hidden OpenCV's KCF and MOSSE lose it: absent, confidence 0; when it
// reappears where it was last seen they report it again. (CSRT is left out: with its default
// psr_threshold it keeps reporting the background here, and once its update() has returned
// false it never recovers, see OpenCvTracker.h.)
TEST(OpenCvTrackers, KcfAndMosseReportAbsentWhileHiddenAndRecover) {
    MovingSquareOptions options;
    options.shift_px_per_frame = {2, 1};
    options.hidden_from = 10;
    options.hidden_to = 20;
    const SyntheticSequence sequence(options);
    const PluginLibrary plugin(kOpenCvPluginPath);
    for (const char* type : {"kcf", "mosse"}) {
        SCOPED_TRACE(type);
        TrackerInstance tracker(plugin.Table(), type, "{}");
        ASSERT_EQ(tracker.Init(sequence.Frame(0), sequence.Truth(0)), RGBDBENCH_OK);
        for (int i = 1; i < sequence.FrameCount(); ++i) {
            RgbdbenchResult result{};
            ASSERT_EQ(tracker.Update(sequence.Frame(i), result), RGBDBENCH_OK);
            if (sequence.Visible(i)) {
                ASSERT_TRUE(result.present) << "frame " << i;
                EXPECT_LT(CentreError(result.box, sequence.Truth(i)), 3.0) << "frame " << i;
            } else {
                EXPECT_FALSE(result.present) << "frame " << i;
                EXPECT_EQ(result.confidence, 0.0) << "frame " << i;
            }
        }
    }
}

TEST(OpenCvTrackers, ReportConfidenceOneWhenPresent) {
    const SyntheticSequence sequence = SlowSequence();
    const PluginLibrary plugin(kOpenCvPluginPath);
    for (const char* type : {"csrt", "kcf", "mosse"}) {
        SCOPED_TRACE(type);
        TrackerInstance tracker(plugin.Table(), type, "{}");
        ASSERT_EQ(tracker.Init(sequence.Frame(0), sequence.Truth(0)), RGBDBENCH_OK);
        RgbdbenchResult result{};
        ASSERT_EQ(tracker.Update(sequence.Frame(1), result), RGBDBENCH_OK);
        ASSERT_TRUE(result.present);
        EXPECT_EQ(result.confidence, 1.0);
        EXPECT_EQ(result.diagnostic_count, 0);
    }
}

TEST(OpenCvTrackers, UpdateBeforeInitAndBadInitBoxAreErrorsNotCrashes) {
    const SyntheticSequence sequence{MovingSquareOptions{}};
    const PluginLibrary plugin(kOpenCvPluginPath);
    for (const char* type : {"csrt", "kcf", "mosse"}) {
        SCOPED_TRACE(type);
        TrackerInstance tracker(plugin.Table(), type, "{}");
        RgbdbenchResult result{};
        EXPECT_EQ(tracker.Update(sequence.Frame(0), result), RGBDBENCH_ERROR);
        EXPECT_NE(tracker.LastError().find("before"), std::string::npos) << tracker.LastError();
        EXPECT_EQ(tracker.Init(sequence.Frame(0), RgbdbenchBox{400, 10, 20, 20}), RGBDBENCH_ERROR);
        EXPECT_NE(tracker.LastError().find("outside"), std::string::npos) << tracker.LastError();
        EXPECT_EQ(tracker.Init(sequence.Frame(0), RgbdbenchBox{10, 10, 0, 20}), RGBDBENCH_ERROR);
        EXPECT_NE(tracker.LastError().find("empty"), std::string::npos) << tracker.LastError();
    }
}

// A second init() restarts tracking cleanly (each Init builds a fresh OpenCV tracker).
TEST(OpenCvTrackers, ReinitialisingRestartsTracking) {
    const SyntheticSequence sequence = SlowSequence();
    const PluginLibrary plugin(kOpenCvPluginPath);
    for (const char* type : {"csrt", "kcf", "mosse"}) {
        SCOPED_TRACE(type);
        TrackerInstance tracker(plugin.Table(), type, "{}");
        ASSERT_EQ(tracker.Init(sequence.Frame(0), sequence.Truth(0)), RGBDBENCH_OK);
        RgbdbenchResult result{};
        ASSERT_EQ(tracker.Update(sequence.Frame(1), result), RGBDBENCH_OK);
        ASSERT_EQ(tracker.Init(sequence.Frame(10), sequence.Truth(10)), RGBDBENCH_OK);
        for (int i = 11; i < 20; ++i) {
            ASSERT_EQ(tracker.Update(sequence.Frame(i), result), RGBDBENCH_OK);
            ASSERT_TRUE(result.present) << "frame " << i;
            EXPECT_LT(CentreError(result.box, sequence.Truth(i)), 3.0) << "frame " << i;
        }
    }
}

// While the square is hidden the best NCC falls below match_threshold: absent, with that NCC as
// the confidence; when it reappears where it was last seen the matcher finds it again.
TEST(TemplateMatcher, ReportsAbsentWhileHiddenAndRecovers) {
    MovingSquareOptions options;
    options.hidden_from = 15;
    options.hidden_to = 20;
    const SyntheticSequence sequence(options);
    const PluginLibrary plugin(kExamplePluginPath);
    TrackerInstance tracker(plugin.Table(), "template_matcher", R"({"match_threshold": 0.6})");
    ASSERT_EQ(tracker.Init(sequence.Frame(0), sequence.Truth(0)), RGBDBENCH_OK);
    for (int i = 1; i < sequence.FrameCount(); ++i) {
        RgbdbenchResult result{};
        ASSERT_EQ(tracker.Update(sequence.Frame(i), result), RGBDBENCH_OK) << tracker.LastError();
        if (sequence.Visible(i)) {
            ASSERT_TRUE(result.present) << "frame " << i;
            EXPECT_LT(CentreError(result.box, sequence.Truth(i)), 1e-9) << "frame " << i;
            EXPECT_GT(result.confidence, 0.99) << "frame " << i;
        } else {
            EXPECT_FALSE(result.present) << "frame " << i;
            EXPECT_LT(result.confidence, 0.6) << "frame " << i;
        }
    }
}

// The example's diagnostic reads the depth at the box centre, through depth_stride_bytes.
TEST(TemplateMatcher, ReportsCentreDepthAsDiagnostic) {
    const SyntheticSequence sequence{MovingSquareOptions{}};
    const PluginLibrary plugin(kExamplePluginPath);
    TrackerInstance tracker(plugin.Table(), "template_matcher", "{}");
    ASSERT_EQ(tracker.Init(sequence.Frame(0), sequence.Truth(0)), RGBDBENCH_OK);
    for (int i = 1; i < 5; ++i) {
        RgbdbenchResult result{};
        ASSERT_EQ(tracker.Update(sequence.Frame(i), result), RGBDBENCH_OK);
        ASSERT_EQ(result.diagnostic_count, 1);
        EXPECT_STREQ(result.diagnostic_names[0], "centre_depth_mm");
        EXPECT_EQ(result.diagnostic_values[0], sequence.Options().square_depth_mm);
    }
}

// search_radius_px from the JSON reaches the tracker: the square moves (4, 2) px per frame, so a
// radius of 3 px cannot reach it and a radius of 4 px can.
TEST(TemplateMatcher, SearchRadiusLimitsHowFarItLooks) {
    const SyntheticSequence sequence{MovingSquareOptions{}};
    const PluginLibrary plugin(kExamplePluginPath);
    for (const auto& [radius_px, reaches] : {std::pair{3, false}, std::pair{4, true}}) {
        SCOPED_TRACE(radius_px);
        TrackerInstance tracker(
            plugin.Table(), "template_matcher",
            R"({"match_threshold": 0.95, "search_radius_px": )" + std::to_string(radius_px) + "}");
        ASSERT_EQ(tracker.Init(sequence.Frame(0), sequence.Truth(0)), RGBDBENCH_OK);
        RgbdbenchResult result{};
        ASSERT_EQ(tracker.Update(sequence.Frame(1), result), RGBDBENCH_OK);
        EXPECT_EQ(result.present != 0, reaches);
    }
}

}  // namespace
}  // namespace rgbdbench::tests
