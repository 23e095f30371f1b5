// The "otr" plugin's tracker: OTR of Kart et al. (CVPR 2019) with preimage and view_specific
// (the defaults), its ablations OTR-VS (view_specific false) and OTR-3D-VS (i.e. CSR-rgbd++;
// both false). A CSR-DCF with DSST scale whose
// learning mask is either the color + depth segmentation or, when the 3D pre-image (a surfel
// model of the target aligned by ICP, preimage/) fits the frame, the model's projection; and a
// presence test (response ratio + mask area) that reports the target absent while lost and
// freezes every model meanwhile.
//
// Per frame (Update, one private method per stage): localise at the last position (Localise;
// while lost, Redetect) -> DSST scale at the new position -> segment there -> measure the
// presence and occluder cues (Measure) -> the frame's verdict (FrameVerdict.h: present? which
// models learn?) -> if present: Accept the position, the pre-image step (FitPreimage: ICP,
// fusion, projection) -> learn (filter with the projected mask when the fit passed, else the
// segmentation; channel weights, scale model, histograms, as the verdict allows) ->
// view_specific: store a snapshot of the filter when the pre-image's aspect ratio moved by
// more than tau_rho; every N_R frames localise with the best of all snapshots -> Report.
// While lost, the filter (view_specific: also every snapshot) searches, zero-padded and without
// window, a region around the last confident position that grows every lost frame; the
// presence test at its best peak ends the loss (details: RedetectionOptions, PresenceTest).
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <rgbdbench/plugin.hpp>
#include <string>
#include <vector>

#include "FrameVerdict.h"
#include "ModelBoxShape.h"
#include "OtrParameters.h"
#include "core/CorrelationFilter.h"
#include "core/Features.h"
#include "core/FilterModel.h"
#include "core/OccluderCue.h"
#include "core/PresenceTest.h"
#include "core/Redetector.h"
#include "core/ScaleEstimator.h"
#include "core/Segmentation.h"
#include "core/ViewSnapshots.h"
#include "preimage/Preimage.h"

namespace rgbdbench::otr {

class OtrTracker final : public Tracker {
public:
    explicit OtrTracker(const std::string& parameters_json);
    explicit OtrTracker(const OtrParameters& parameters);
    // Writes the model to export_model_path when that is set (an error goes to stderr).
    ~OtrTracker() override;

    // What the pre-image did in the last Update (all false/0 without pre-image).
    struct PreimageState {
        bool passed = false;     // ICP passed: the model was fused and follows the target
        bool mask_used = false;  // ... and its projected mask was the learning mask
        float aspect_ratio = 0;  // rho_t: w/h of the last usable projected mask (rho_0 at Init)
    };
    const PreimageState& LastPreimage() const { return preimage_state_; }
    // The last frame's candidate learning masks in image coordinates (CV_8U, 255 = target):
    // the segmentation (inside the box) and the projected pre-image (empty when none). For
    // measurements (bench/), not part of the plugin ABI.
    struct LearningMasks {
        cv::Mat segmentation;
        cv::Mat preimage;
        bool used_preimage = false;
    };
    const LearningMasks& LastMasks() const { return last_masks_; }
    // The pre-image, or nullptr when preimage is off or the frames have no depth/intrinsics.
    const preimage::Preimage* GetPreimage() const { return preimage_.get(); }
    // The view-specific snapshots (always empty without view_specific).
    const ViewSnapshots& Snapshots() const { return snapshots_; }
    // The current filter h_t and its channel weights.
    const FilterModel& CurrentFilter() const { return filter_; }

    void Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) override;
    TrackResult Update(const RgbdbenchFrame& frame) override;

    const OtrParameters& Parameters() const { return params_; }
    bool HasColorNames() const { return table_ != nullptr; }

private:
    struct Geometry {
        float rescale = 1;  // template pixels per image pixel at scale 1
        int cell_px = 4;
        cv::Size map_size;     // feature map, cells
        cv::Size template_px;  // map_size * cell
        cv::Size2f region_px;  // image region of the template at scale 1
    };
    struct Patch {
        cv::Mat rgb, depth;  // template resolution; depth empty without depth
        cv::Rect2f box;      // target box in patch pixels
    };

    Patch Cut(const cv::Mat& rgb, const cv::Mat& depth, cv::Point2f centre, float scale) const;
    std::vector<cv::Mat> FeatureSpectra(const Patch& patch) const;
    // spectra: FeatureSpectra(patch); projected: the pre-image's mask in patch coordinates
    // (CV_8U), the learning mask instead of the segmentation when not empty
    // (core/LearningMask.h).
    void Learn(const Patch& patch, const std::vector<cv::Mat>& spectra,
               const SegmentationResult* segmentation, bool first,
               const cv::Mat& projected = cv::Mat());
    // The segmentation inside the box, in image coordinates.
    cv::Mat SegmentationInImage(const SegmentationResult& seg, const Patch& patch,
                                cv::Point2f centre, float scale, cv::Size image) const;
    // The filter's box at the current centre with the given scale.
    RgbdbenchBox BoxAt(float scale) const;

    // The stages of Update, in order.
    // Where the target seems to be this frame, before the presence test.
    struct Localisation {
        Peak peak;           // of the filter that located it
        cv::Point2f centre;  // image pixels
        float scale = 1;
        bool redetected = false;  // searched for as lost (Redetect), not tracked (Localise)
        int snapshot = -1;        // the snapshot that found it (-1: the current filter)
        cv::Mat scale_samples;    // EstimateScale's samples at (centre, the last scale) ...
        bool scale_kept = false;  // ... reusable by the scale update when the scale stayed
    };
    // Tracking: the current filter at the last position and scale, and every N_R frames the
    // best snapshot when it beats the current filter.
    struct Candidates {
        std::vector<cv::Mat> spectra;  // of the search patch
        Localisation current;
        std::optional<Localisation> snapshot;
    };
    Candidates Localise(const cv::Mat& rgb, const cv::Mat& depth) const;
    // Re-detection: the best candidate filter over the grown search region around centre_,
    // with view_specific refined at the depth-ratio scale.
    Localisation Redetect(const cv::Mat& rgb, const cv::Mat& depth);
    // DSST at the localised centre.
    void EstimateScale(const cv::Mat& rgb, Localisation& at) const;
    // The presence cues and the occluder cue at the localised box.
    FrameEvidence Measure(const Localisation& at, const Patch& here, const SegmentationResult& seg,
                          const cv::Mat& depth) const;
    // One localisation judged, without changing the tracker: clamped to the image, scaled
    // (EstimateScale unless re-detected), segmented, measured and given the frame's verdict.
    struct Examination {
        Localisation at;
        Patch here;  // at the localised centre and scale
        SegmentationResult seg;
        FrameEvidence evidence;
        FrameVerdict verdict;
    };
    Examination Examine(const cv::Mat& rgb, const cv::Mat& depth, Localisation at) const;
    // The target is present: tracking goes on from where it was localised (after a
    // view-specific re-detection, with the filter that found it).
    void Accept(const Localisation& at);
    // Whether the snapshot that localised the frame (if any) becomes the current filter: when
    // the target is present (Accept: a re-detection, or a tracked frame's evaluation, which
    // Update has already discarded unless confident with snapshot_takeover_needs_confidence),
    // and, while it is being tracked, also when it is not (possible only without
    // snapshot_takeover_needs_confidence); never for a failed re-detection.
    static bool SnapshotTakesOver(const Localisation& at, const FrameVerdict& verdict) {
        return at.snapshot >= 0 && (verdict.present || !at.redetected);
    }
    // The pre-image step at the accepted position; returns its projected mask in patch
    // coordinates when it may be the learning mask (else empty).
    cv::Mat FitPreimage(const RgbdbenchFrame& frame, const cv::Mat& rgb, const cv::Mat& depth,
                        preimage::PreimageStep& step);
    // View-specific snapshots on a confident frame (the current filter, before or after this
    // frame's update: snapshot_before_update); view_fft: its training features.
    void OfferSnapshot(const preimage::PreimageStep& step, const std::vector<cv::Mat>& view_fft);
    // Whether the presence history is long enough for a snapshot's typical peak
    // (snapshot_min_history_frames).
    bool HistoryKnown() const;
    // Makes snapshot index the current filter (ViewSnapshots::Adopt), carrying the presence
    // history over into its units with own_reference.
    void AdoptSnapshot(int index);
    // The frame's result; box_scale: the reported box's scale (this frame's, or with
    // box_previous_scale the one it started from).
    TrackResult Report(const FrameVerdict& verdict, const FrameEvidence& evidence,
                       const Localisation& at, const SegmentationResult& seg,
                       const preimage::PreimageStep& pstep, float box_scale) const;

    OtrParameters params_;
    std::shared_ptr<const ColorNamesTable> table_;
    std::unique_ptr<FeatureExtractor> features_;

    // Per-sequence state.
    Geometry g_;
    cv::Mat window_, label_fft_;
    FilterModel filter_;  // the current filter h_t and its channel weights
    // This frame's channel detection reliability (channel_detection_reliability; empty: 1).
    std::vector<float> detection_reliability_;
    ScaleEstimator scale_estimator_;
    ColorDepthSegmenter segmenter_;
    PresenceTest presence_;
    OccluderCue occluder_;
    ViewSnapshots snapshots_;  // empty without view_specific
    Redetector redetector_;
    std::optional<float> initial_depth_mm_;  // D_0: median depth in the initial box
    int frame_ = 0;                          // updates since Init
    cv::Point2f centre_;
    cv::Size2f base_size_;
    float scale_ = 1, min_scale_ = 0, max_scale_ = 0;
    int lost_frames_ = 0;
    int reacquired_frame_ = 0;  // frame_ of the last re-acquisition (0: none yet)
    int failed_fits_ = 0;       // the pre-image's failed fits in a row since (re)acquisition
    bool initialised_ = false;

    // Pre-image state (null when off or without depth).
    std::unique_ptr<preimage::Preimage> preimage_;
    preimage::PinholeCamera camera_;
    PreimageState preimage_state_;
    LearningMasks last_masks_;
    ModelBoxShape box_shape_;  // box_from_model "shape"
};

}  // namespace rgbdbench::otr
