// The pre-image inside the tracker (OTR-VS): on a rendered turning box the fit passes, the
// projected mask becomes the learning mask and matches the true mask, rho_t follows the
// turn, the model is written as PLY when the tracker ends; with preimage off nothing of it runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>

#include "OtrTracker.h"
#include "RenderedObject.h"
#include "TrackDiagnostics.h"

namespace rgbdbench::preimage {
namespace {

using namespace testing;
using otr::testing::Diagnostic;

Eigen::Isometry3f Path(int i) {
    return PoseAt(-0.05f + 0.002f * i, 0.01f, 0.9f, 25.0f + 2.0f * i, 20.0f);
}

TEST(OtrTrackerPreimage, LearnsFromTheProjectionOfARenderedTurningBox) {
    const auto box = TexturedBox();
    const auto ply = std::filesystem::temp_directory_path() / "rgbdbench_otr_preimage" / "box.ply";
    std::filesystem::remove_all(ply.parent_path());
    constexpr int kFrames = 30;
    int passed = 0, used = 0;
    double preimage_iou = 0, segmentation_iou = 0;
    float first_aspect = 0, last_aspect = 0;
    {
        otr::OtrTracker tracker("{\"export_model_path\": \"" + ply.string() + "\"}");
        RenderedView view = Render(box, Path(0));
        tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
        ASSERT_NE(tracker.GetPreimage(), nullptr);
        ASSERT_TRUE(tracker.GetPreimage()->Initialised());
        first_aspect = tracker.LastPreimage().aspect_ratio;
        for (int i = 1; i <= kFrames; ++i) {
            view = Render(box, Path(i));
            const TrackResult r = tracker.Update(FrameOf(view, i));
            ASSERT_TRUE(r.present) << "frame " << i;
            const auto& state = tracker.LastPreimage();
            EXPECT_EQ(Diagnostic(r, "preimage_passed"), state.passed ? 1.0 : 0.0);
            EXPECT_EQ(Diagnostic(r, "learning_mask"), state.mask_used ? 1.0 : 0.0);
            passed += state.passed ? 1 : 0;
            used += state.mask_used ? 1 : 0;
            const auto& masks = tracker.LastMasks();
            if (!masks.preimage.empty()) preimage_iou += MaskIou(masks.preimage, view.mask);
            segmentation_iou += MaskIou(masks.segmentation, view.mask);
        }
        last_aspect = tracker.LastPreimage().aspect_ratio;
    }
    EXPECT_GE(passed, kFrames - 2);
    EXPECT_GE(used, kFrames - 2);
    EXPECT_GT(preimage_iou / kFrames, 0.8);
    EXPECT_GT(preimage_iou, segmentation_iou);  // the paper's Fig. 3 claim, on easy data
    // The box turns from showing its 20 cm face to its 10 cm face: rho_t shrinks.
    EXPECT_LT(last_aspect, first_aspect - 0.1f);
    std::ifstream in(ply);
    std::string magic;
    in >> magic;
    EXPECT_EQ(magic, "ply");
    std::filesystem::remove_all(ply.parent_path());
}

TEST(OtrTrackerPreimage, ForegroundFromProjectionLearnsTheHistogramsFromTheProjection) {
    // The authors' histograms learn from the projection while it is the learning mask
    // (foreground_from_projection, with foreground_from_mask). The segmentation of frame i uses
    // the histograms of frames < i: learning from the mask and from the projection agree until
    // a frame after one whose projection was learnt from, then they segment differently;
    // without foreground_from_mask the option changes nothing.
    const auto box = TexturedBox();
    // Without the depth prior the wall behind decides nothing: the colour histograms do.
    otr::OtrTracker mask("{\"use_depth_prior\": false, \"foreground_from_mask\": true}");
    otr::OtrTracker projection("{\"use_depth_prior\": false, \"foreground_from_mask\": true, "
                               "\"foreground_from_projection\": true}");
    otr::OtrTracker plain("{\"use_depth_prior\": false}");
    otr::OtrTracker plain_projection(
        "{\"use_depth_prior\": false, \"foreground_from_projection\": true}");
    RenderedView view = Render(box, Path(0));
    for (otr::OtrTracker* t : {&mask, &projection, &plain, &plain_projection})
        t->Init(FrameOf(view, 0), BoxOf(view.mask));
    int first_used = -1, first_different = -1;
    for (int i = 1; i <= 12; ++i) {
        view = Render(box, Path(i));
        for (otr::OtrTracker* t : {&mask, &projection, &plain, &plain_projection})
            ASSERT_TRUE(t->Update(FrameOf(view, i)).present) << "frame " << i;
        const bool same = cv::countNonZero(mask.LastMasks().segmentation !=
                                           projection.LastMasks().segmentation) == 0;
        if (!same && first_different < 0) first_different = i;
        EXPECT_EQ(cv::countNonZero(plain.LastMasks().segmentation !=
                                   plain_projection.LastMasks().segmentation),
                  0)
            << "frame " << i;
        if (projection.LastPreimage().mask_used && first_used < 0) first_used = i;
    }
    ASSERT_GE(first_used, 1);
    ASSERT_GT(first_different, first_used);  // never before a projection was learnt from
}

TEST(OtrTrackerPreimage, OffMeansNoPreimage) {
    otr::OtrTracker tracker("{\"preimage\": false, \"view_specific\": false}");
    const RenderedView view = Render(TexturedBox(), Path(0));
    tracker.Init(FrameOf(view, 0), BoxOf(view.mask));
    EXPECT_EQ(tracker.GetPreimage(), nullptr);
    const TrackResult r = tracker.Update(FrameOf(Render(TexturedBox(), Path(1)), 1));
    EXPECT_EQ(r.diagnostics.size(), 7u);  // the 2D tracker's 6 and the verdict's rule only
    EXPECT_FALSE(tracker.LastPreimage().passed);
    EXPECT_TRUE(tracker.LastMasks().preimage.empty());
}

}  // namespace
}  // namespace rgbdbench::preimage
