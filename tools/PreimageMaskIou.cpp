// The paper's Fig. 3 claim, measured: is the projected pre-image a better learning mask than the
// colour + depth segmentation? Runs OTR-VS (OtrTracker, preimage on) over the rendered suite's
// sequences and compares, in every frame where the tracker reports the target and the target
// is visible, both candidate masks (image coordinates) with the true target mask (mask/).
//
//   build/tools/preimage_mask_iou SUITE_DIR [PARAMETERS_JSON] [DUMP_DIR]
//
// PREIMAGE_MASK_IOU_TRACE=1 prints every frame's ICP diagnostics to stderr. With DUMP_DIR, every 10th frame is written as DUMP_DIR/<seq>-<frame>.png: the colour image
// with the true mask's outline (green), the segmentation (red) and the projection (blue).
//
// PARAMETERS_JSON: an object of otr parameters over the OTR-VS defaults, e.g.
// '{"icp_use_photometric": true}'. Per sequence and overall (frames pooled): mean IoU of the segmentation (inside the box, as
// the filter sees it), mean IoU of the projection over the frames where it was the learning
// mask, the fraction of frames where ICP passed and where the projection was the learning mask,
// the mean IoU of the mask actually learnt from, and the mean thread CPU time of an Update (ms,
// every frame).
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
    int frames = 0, used = 0, fitted = 0, updates = 0;
    double update_ms = 0;
    double segmentation = 0, preimage = 0, learnt = 0;
    void Add(const Sums& o) {
        frames += o.frames, used += o.used, fitted += o.fitted;
        updates += o.updates, update_ms += o.update_ms;
        segmentation += o.segmentation, preimage += o.preimage, learnt += o.learnt;
    }
    void Print(const std::string& name) const {
        std::printf("%-20s %6d %10.3f %10.3f %8.2f %8.2f %10.3f %8.1f\n", name.c_str(), frames,
                    frames ? segmentation / frames : 0.0, used ? preimage / used : 0.0,
                    frames ? static_cast<double>(fitted) / frames : 0.0,
                    frames ? static_cast<double>(used) / frames : 0.0,
                    frames ? learnt / frames : 0.0, updates ? update_ms / updates : 0.0);
    }
};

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
        nlohmann::json merged = nlohmann::json::parse(tools::OtrVariantParameters(true, std::string()));
        if (argc >= 3 && std::string(argv[2]).size() > 0) merged.update(nlohmann::json::parse(argv[2]));
        const std::string params = merged.dump();
        std::printf("%-20s %6s %10s %10s %8s %8s %10s %8s\n", "sequence", "frames", "IoU seg.",
                    "IoU pre.", "ICP pass", "pre. used", "IoU learnt", "CPU ms");
        Sums all;
        for (const harness::Sequence& seq : tools::LoadSequences(argv[1])) {
            otr::OtrTracker tracker(params);
            harness::FrameLoader loader(seq);
            const harness::Frame first = loader.Load(0);
            const metrics::Box& b = seq.init_box;
            tracker.Init(tools::AbiFrame(first, seq), RgbdbenchBox{b.x, b.y, b.w, b.h});
            Sums sums;
            for (int i = 1; i < seq.FrameCount(); ++i) {
                const harness::Frame frame = loader.Load(i);
                const double t0 = ThreadCpuMs();
                const TrackResult r = tracker.Update(tools::AbiFrame(frame, seq));
                sums.update_ms += ThreadCpuMs() - t0;
                ++sums.updates;
                const cv::Mat truth = tools::SuiteMask(seq, i);
                if (!r.present || truth.empty() || cv::countNonZero(truth) == 0) continue;
                const auto& masks = tracker.LastMasks();
                const double seg = MaskIou(masks.segmentation, truth);
                if (!dump.empty() && i % 10 == 0) {
                    cv::Mat bgr;
                    cv::cvtColor(frame.rgb, bgr, cv::COLOR_RGB2BGR);
                    Outline(bgr, truth, {0, 255, 0});
                    Outline(bgr, masks.segmentation, {0, 0, 255});
                    Outline(bgr, masks.preimage, {255, 0, 0});
                    cv::imwrite(dump + "/" + seq.name + "-" + std::to_string(i) + ".png", bgr);
                }
                ++sums.frames;
                sums.segmentation += seg;
                sums.fitted += Diagnostic(r, "preimage_passed") > 0 ? 1 : 0;
                if (std::getenv("PREIMAGE_MASK_IOU_TRACE"))
                    std::fprintf(stderr, "%s %d err %.3g rms %.4f inliers %.0f passed %.0f\n",
                                 seq.name.c_str(), i, Diagnostic(r, "icp_error"),
                                 Diagnostic(r, "icp_rms_m"), Diagnostic(r, "icp_inliers"),
                                 Diagnostic(r, "preimage_passed"));
                if (masks.used_preimage) {
                    const double pre = MaskIou(masks.preimage, truth);
                    ++sums.used;
                    sums.preimage += pre;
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
