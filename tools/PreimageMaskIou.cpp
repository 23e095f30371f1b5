// The paper's Fig. 3 claim, measured: is the projected pre-image a better learning mask than the
// colour + depth segmentation? Runs OTR-VS (OtrTracker, preimage on) over the rendered suite's
// sequences and compares, in every frame where the tracker reports the target and the target
// is visible, the candidate masks (image coordinates) with the true target mask (mask/). On the
// same frames it runs OTR-3D-VS, so that the tracking effect of the pre-image is measured on the
// same run (issue 16: apples to apples).
//
//   build/tools/preimage_mask_iou SUITE_DIR [PARAMETERS_JSON] [DUMP_DIR]
//
// PREIMAGE_MASK_IOU_TRACE=1 prints every scored frame's ICP diagnostics, the projection's depth
// agreement and its agreement with the segmentation (the quality signals the learning-mask
// rule uses, preimage/Preimage.h) and both masks' IoU to stderr. With DUMP_DIR, every
// 10th frame is written as DUMP_DIR/<seq>-<frame>.png: the colour image with the true mask's
// outline (green), the segmentation (red), the projection (blue) and the box (yellow).
//
// PARAMETERS_JSON: an object of otr parameters over the OTR-VS defaults (both variants get it),
// e.g. '{"icp_use_photometric": true}'. Columns, per sequence and overall (frames pooled):
//   frames      frames scored (OTR-VS reports the target and it is visible)
//   IoU seg.    the segmentation (inside the box, as the filter sees it), every scored frame
//   pre. used   the share of scored frames whose learning mask was the projection
//   IoU pre.    the projection where it was the learning mask (cut to the box as learnt, unless
//               mask_clip_projection_to_box is off; the filter grid's resampling and dilation
//               are not modelled: these are image-resolution IoUs)
//   pre. all    the same frames' whole projection, not clipped to the box (the authors' mask)
//   seg. same   the segmentation over exactly those frames
//   IoU learnt  the mask actually learnt from (the projection where used, else the segmentation)
//   S VS, S 3D  success (PTB: overlap >= 0.5, both absent = 1; frames 1..n-1) of OTR-VS and
//               OTR-3D-VS against the suite's boxes; AO VS, AO 3D their average overlap
//   CPU ms      mean thread CPU time of an OTR-VS Update (every frame)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "OtrTracker.h"
#include "SequenceFrames.h"
#include "ThreadCpuTime.h"
#include "harness/dataset/FrameLoader.h"
#include "metrics/Overlap.h"
#include "preimage/ModelProjection.h"

namespace {

using namespace rgbdbench;

double MaskIou(const cv::Mat& a, const cv::Mat& b) {
    const double inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
    return uni > 0 ? inter / uni : 0.0;
}

void Outline(cv::Mat& bgr, const cv::Mat& mask, const cv::Scalar& color) {
    if (mask.empty()) return;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(bgr, contours, -1, color, 2);
}

double Diagnostic(const TrackResult& r, const std::string& name) {
    for (const auto& [key, value] : r.diagnostics)
        if (key == name) return value;
    return 0;
}

using rgbdbench::tools::ThreadCpuMs;

struct Sums {
    int frames = 0, used = 0, updates = 0, scored = 0;
    double update_ms = 0;
    double segmentation = 0, preimage = 0, preimage_alone = 0, segmentation_used = 0, learnt = 0;
    double success_vs = 0, success_3d = 0, overlap_vs = 0, overlap_3d = 0;
    void Add(const Sums& o) {
        frames += o.frames, used += o.used, updates += o.updates, scored += o.scored;
        update_ms += o.update_ms;
        segmentation += o.segmentation, preimage += o.preimage, preimage_alone += o.preimage_alone;
        segmentation_used += o.segmentation_used, learnt += o.learnt;
        success_vs += o.success_vs, success_3d += o.success_3d;
        overlap_vs += o.overlap_vs, overlap_3d += o.overlap_3d;
    }
    static void Header() {
        std::printf("%-20s %6s %8s %9s %8s %9s %9s %10s %6s %6s %6s %6s %7s\n", "sequence",
                    "frames", "IoU seg.", "pre. used", "IoU pre.", "pre. all", "seg. same",
                    "IoU learnt", "S VS", "S 3D", "AO VS", "AO 3D", "CPU ms");
    }
    void Print(const std::string& name) const {
        auto ratio = [](double a, int n) { return n > 0 ? a / n : 0.0; };
        std::printf(
            "%-20s %6d %8.3f %9.2f %8.3f %9.3f %9.3f %10.3f %6.3f %6.3f %6.3f %6.3f %7.1f\n",
            name.c_str(), frames, ratio(segmentation, frames), ratio(used, frames),
            ratio(preimage, used), ratio(preimage_alone, used), ratio(segmentation_used, used),
            ratio(learnt, frames), ratio(success_vs, scored), ratio(success_3d, scored),
            ratio(overlap_vs, scored), ratio(overlap_3d, scored), ratio(update_ms, updates));
    }
};

// PTB overlap of a tracker's report with the suite's box (both absent = 1).
double Overlap(const harness::Sequence& seq, int i, const TrackResult& r) {
    if (!seq.HasGroundTruth()) return 0;
    const metrics::MaybeBox prediction =
        r.present ? metrics::MaybeBox(metrics::Box{r.box.x, r.box.y, r.box.w, r.box.h})
                  : std::nullopt;
    return metrics::ComputePascalOverlap(seq.ground_truth[static_cast<size_t>(i)], prediction,
                                         metrics::PixelConvention::kContinuous, true)
        .value_or(0.0);
}

// The box's pixels (image size, 255 inside).
cv::Mat BoxMask(cv::Size size, const RgbdbenchBox& b) {
    cv::Mat m = cv::Mat::zeros(size, CV_8U);
    const cv::Rect r =
        cv::Rect(cv::Point(static_cast<int>(std::floor(b.x)), static_cast<int>(std::floor(b.y))),
                 cv::Point(static_cast<int>(std::ceil(b.x + b.w)),
                           static_cast<int>(std::ceil(b.y + b.h)))) &
        cv::Rect(0, 0, size.width, size.height);
    m(r).setTo(255);
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || argc > 4) {
        std::cerr << "usage: " << argv[0] << " SUITE_DIR [PARAMETERS_JSON] [DUMP_DIR]\n";
        return 2;
    }
    cv::setNumThreads(0);
    try {
        const std::string dump = argc == 4 ? argv[3] : "";
        if (!dump.empty()) std::filesystem::create_directories(dump);
        // OTR-VS (colour names from the built-in table); PARAMETERS_JSON's keys override.
        nlohmann::json merged =
            nlohmann::json::parse(tools::OtrVariantParameters(true, std::string()));
        if (argc >= 3 && std::string(argv[2]).size() > 0)
            merged.update(nlohmann::json::parse(argv[2]));
        const std::string params = merged.dump();
        nlohmann::json merged_3d = merged;
        merged_3d["preimage"] = false;
        const std::string params_3d = merged_3d.dump();
        Sums::Header();
        Sums all;
        for (const harness::Sequence& seq : tools::LoadSequences(argv[1])) {
            otr::OtrTracker tracker(params), tracker_3d(params_3d);
            harness::FrameLoader loader(seq);
            const harness::Frame first = loader.Load(0);
            const metrics::Box& b = seq.init_box;
            tracker.Init(tools::AbiFrame(first, seq), RgbdbenchBox{b.x, b.y, b.w, b.h});
            tracker_3d.Init(tools::AbiFrame(first, seq), RgbdbenchBox{b.x, b.y, b.w, b.h});
            Sums sums;
            for (int i = 1; i < seq.FrameCount(); ++i) {
                const harness::Frame frame = loader.Load(i);
                const double t0 = ThreadCpuMs();
                const TrackResult r = tracker.Update(tools::AbiFrame(frame, seq));
                sums.update_ms += ThreadCpuMs() - t0;
                ++sums.updates;
                const TrackResult r3 = tracker_3d.Update(tools::AbiFrame(frame, seq));
                const double o = Overlap(seq, i, r), o3 = Overlap(seq, i, r3);
                ++sums.scored;
                sums.overlap_vs += o, sums.overlap_3d += o3;
                sums.success_vs += o >= 0.5 ? 1 : 0, sums.success_3d += o3 >= 0.5 ? 1 : 0;
                const cv::Mat truth = tools::SuiteMask(seq, i);
                if (!r.present || truth.empty() || cv::countNonZero(truth) == 0) continue;
                const auto& masks = tracker.LastMasks();
                const double seg = MaskIou(masks.segmentation, truth);
                const cv::Mat box = BoxMask(truth.size(), r.box);
                if (!dump.empty() && i % 10 == 0) {
                    cv::Mat bgr;
                    cv::cvtColor(frame.rgb, bgr, cv::COLOR_RGB2BGR);
                    Outline(bgr, truth, {0, 255, 0});
                    Outline(bgr, masks.segmentation, {0, 0, 255});
                    Outline(bgr, masks.preimage, {255, 0, 0});
                    Outline(bgr, box, {0, 255, 255});
                    cv::imwrite(dump + "/" + seq.name + "-" + std::to_string(i) + ".png", bgr);
                }
                ++sums.frames;
                sums.segmentation += seg;
                if (std::getenv("PREIMAGE_MASK_IOU_TRACE")) {
                    // The projection's own quality signal, recomputed at the model's pose.
                    float agreement = -1;
                    if (const preimage::Preimage* pre = tracker.GetPreimage();
                        pre && !frame.depth.empty()) {
                        const auto& k = seq.intrinsics;
                        const preimage::PinholeCamera camera{
                            static_cast<float>(k.fx), static_cast<float>(k.fy),
                            static_cast<float>(k.cx), static_cast<float>(k.cy)};
                        agreement = preimage::ProjectModel(
                                        pre->Model(), pre->Model().camera_from_object, camera,
                                        truth.size(), pre->Options().projection, frame.depth)
                                        .depth_agreement;
                    }
                    std::fprintf(
                        stderr,
                        "%s %d err %.3g rms %.4f inliers %.0f coverage %.3f passed %.0f used %d "
                        "agreement %.3f seg_agreement %.3f iou_pre %.3f iou_seg %.3f\n",
                        seq.name.c_str(), i, Diagnostic(r, "icp_error"), Diagnostic(r, "icp_rms_m"),
                        Diagnostic(r, "icp_inliers"), Diagnostic(r, "icp_model_coverage"),
                        Diagnostic(r, "preimage_passed"), masks.used_preimage ? 1 : 0, agreement,
                        preimage::SegmentationAgreement(masks.preimage, masks.segmentation),
                        masks.preimage.empty() ? 0.0 : MaskIou(masks.preimage & box, truth), seg);
                }
                if (masks.used_preimage) {
                    // As the tracker learns it (core/LearningMask.h): the projection inside the
                    // box, or all of it with mask_clip_projection_to_box off.
                    const double pre = tracker.Parameters().learning_mask.clip_projection_to_box
                                           ? MaskIou(masks.preimage & box, truth)
                                           : MaskIou(masks.preimage, truth);
                    ++sums.used;
                    sums.preimage += pre;
                    sums.preimage_alone += MaskIou(masks.preimage, truth);
                    sums.segmentation_used += seg;
                    sums.learnt += pre;
                } else {
                    sums.learnt += seg;
                }
            }
            sums.Print(seq.name);
            all.Add(sums);
        }
        all.Print("all (frames pooled)");
    } catch (const std::exception& e) {
        std::cerr << "preimage_mask_iou: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
