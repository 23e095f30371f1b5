// The "otr" plugin's tracker. So far the variant OTR-3D-VS of Kart et al. (CVPR 2019), i.e.
// CSR-rgbd++: a CSR-DCF whose learning mask is the colour + depth segmentation, DSST scale,
// and a presence test (response ratio + mask area) that reports the target absent while lost
// and freezes every model meanwhile.
//
// Per frame: localise at the last position -> DSST scale at the new position -> segment there
// -> presence test -> if present, learn (filter, channel weights, histograms, scale model).
// While lost, the filter searches (zero-padded, no window) a region around the last confident
// position that grows every lost frame; the presence test at its best peak ends the loss.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <rgbdbench/plugin.hpp>
#include <string>
#include <vector>

#include "OtrParameters.h"
#include "core/CorrelationFilter.h"
#include "core/Features.h"
#include "core/PresenceTest.h"
#include "core/ScaleEstimator.h"
#include "core/Segmentation.h"

namespace rgbdbench::otr {

class OtrTracker final : public Tracker {
public:
    explicit OtrTracker(const std::string& parameters_json);
    explicit OtrTracker(const OtrParameters& parameters);

    void Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) override;
    TrackResult Update(const RgbdbenchFrame& frame) override;

    const OtrParameters& Parameters() const { return params_; }
    bool HasColorNames() const { return table_ != nullptr; }

private:
    struct Geometry {
        float rescale = 1;          // template pixels per image pixel at scale 1
        int cell_px = 4;
        cv::Size map_size;          // feature map, cells
        cv::Size template_px;       // map_size * cell
        cv::Size2f region_px;       // image region of the template at scale 1
    };
    struct Patch {
        cv::Mat rgb, depth;  // template resolution; depth empty without depth
        cv::Rect2f box;      // target box in patch pixels
    };

    Patch Cut(const cv::Mat& rgb, const cv::Mat& depth, cv::Point2f centre, float scale) const;
    std::vector<cv::Mat> FeatureSpectra(const Patch& patch) const;
    cv::Mat LearningMask(const Patch& patch, const SegmentationResult* segmentation) const;
    void Learn(const Patch& patch, const SegmentationResult* segmentation, bool first);
    RgbdbenchBox CurrentBox() const;
    // The filter's best peak over the grown search region around centre_ (re-detection).
    Peak Redetect(const cv::Mat& rgb, const cv::Mat& depth, float factor) const;

    OtrParameters params_;
    std::shared_ptr<const ColorNamesTable> table_;
    std::unique_ptr<FeatureExtractor> features_;
    AdmmOptions admm_;

    // Per-sequence state.
    Geometry g_;
    cv::Mat window_, label_fft_;
    std::vector<cv::Mat> filter_;  // spectra
    std::vector<float> weights_;
    ScaleEstimator scale_estimator_;
    ColourDepthSegmenter segmenter_;
    PresenceTest presence_;
    cv::Point2f centre_;
    cv::Size2f base_size_;
    float scale_ = 1, min_scale_ = 0, max_scale_ = 0;
    int lost_frames_ = 0;
    bool initialised_ = false;
};

}  // namespace rgbdbench::otr
