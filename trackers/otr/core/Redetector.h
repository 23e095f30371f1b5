// Re-detection of a lost target (FuCoLoT, Lukezic et al., ACCV 2018, as used by OTR; see
// docs/otr.md). While lost, the search region around the last confident position
// grows by alpha_s per lost frame: region side = template side * min(max_factor, alpha_s^k).
// Each candidate filter (the current one and every view-specific snapshot) is zero-padded in
// space to the region's feature-map size and correlated with the region's features through
// the FFT, without a cosine window, so that a target anywhere in the region can answer. The
// best response maximum over all candidates gives the position and the filter h^(m).
//
// The scale of the re-detected target is not searched: it is the last one or, with
// depth_ratio_scale, follows from depth, s = D_0 / D_t, the median target depth at
// initialisation over the median depth in the box now.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "CorrelationFilter.h"
#include "FilterModel.h"
#include "ViewSnapshots.h"

namespace rgbdbench::otr {

struct RedetectionOptions {
    float growth = 1.07f;  // alpha_s: region side factor per lost frame
    // The largest region, in template sides. The default 100 is FuCoLoT's and the authors'
    // rule (no bound: the region grows until it covers the image); a small value (e.g. 2)
    // bounds the cost while lost. Measured on suite seed 1, full OTR: 2 gave success 0.681,
    // 100 (with depth_ratio_scale) 0.702 (docs/results.md).
    float max_factor = 100.0f;
    // FuCoLoT's scale of the re-detected target, s = D_0 / D_t (see below); false: the scale
    // at which it was lost.
    bool depth_ratio_scale = true;
    // The authors' region search (redetection/target_redetect.m 108-110, 175-177) sums the
    // channels' responses with equal weights 1/C for every filter; false: each filter's own
    // channel reliability weights, as in tracking (ours). Adopted with the next two: three seeds
    // of the rendered suite, docs/otr-vs-reference.md section 6.
    bool uniform_channel_weights = true;
    // The authors' search tries only the snapshots once there is one (target_redetect.m 59-60;
    // their filter at the loss is one of them, OtrParameters::snapshot_at_loss); false: the
    // current filter and every snapshot (ours). With ViewSnapshotOptions::adoption_moves the
    // current filter is tried as well (its view may be in no snapshot).
    bool snapshots_only = true;
};

// Where re-detection looks: a region of the image (centre and size in image pixels) and the
// feature map it is resampled to. Every side of map is at least the template map's and
// exceeds it by an even number of cells (see ZeroPadFilter).
struct SearchRegion {
    cv::Point2f centre_px;
    cv::Size2f size_px;
    cv::Size map;
};

class Redetector {
public:
    explicit Redetector(RedetectionOptions options = {});

    // min(max_factor, growth^lost_frames), >= 1.
    float SearchFactor(int lost_frames) const;
    // The region's feature-map side for a template map of map_side cells: map_side * factor
    // rounded, at least map_side, with an even margin (region - map) so that the template's
    // centre cell and the region's centre cell coincide.
    static int RegionMapSide(int map_side, float factor);

    // The template region (template_side_px square at the current scale, map_side cells)
    // grown by factor around centre_px and clipped to the image (FuCoLoT, the authors' code):
    // it can grow to cover the whole image while its cost stays bounded by the image's size.
    // Rounded out to whole cells with even margins (at least the template map) and kept
    // inside the image where it fits; only a region larger than the image reaches beyond it
    // (by up to two cells).
    static SearchRegion RegionInImage(cv::Point2f centre_px, float template_side_px, int map_side,
                                      float factor, cv::Size image);

    // The best of current and every snapshot (snapshots may be null) on the region's feature
    // spectra (no window; the region's map size); with snapshots_only and at least one
    // snapshot, the best snapshot. index -1 is current, >= 0 a snapshot;
    // peak.displacement is in cells from the region's centre. Snapshots are compared in the
    // current filter's units (ViewSnapshots::InCurrentUnits with current_typical).
    //
    // The zero-padded spectra are kept for the next call with the same region size (padding
    // costs two FFTs per channel and candidate; while lost the filters are frozen and the
    // region soon stops changing). Call Forget() whenever a candidate may have changed.
    FilterChoice Search(const std::vector<cv::Mat>& region_features_fft, const FilterModel& current,
                        const ViewSnapshots* snapshots, float current_typical = 0);
    void Forget() { padded_.clear(); }

    const RedetectionOptions& Options() const { return options_; }

private:
    const std::vector<cv::Mat>& Padded(std::size_t slot, const FilterModel& model, cv::Size region);

    RedetectionOptions options_;
    // Slot 0: the current filter, slot i + 1: snapshot i; each for padded_size_ only.
    std::vector<std::vector<cv::Mat>> padded_;
    cv::Size padded_size_;
};

// The filter spectra (feature-map size) zero-padded in space to region (every side at least the
// map's, margins even), centred so that a zero displacement still means "at the centre".
std::vector<cv::Mat> ZeroPadFilter(const std::vector<cv::Mat>& filter_fft, cv::Size region);

// The median of the depths >= min_mm (and > 0) inside box (clipped to the image), only where
// mask (CV_8U of depth's size, optional) is nonzero; nullopt when the box holds none.
// depth: CV_16UC1 in mm.
std::optional<float> MedianDepthMm(const cv::Mat& depth, const cv::Rect2f& box, float min_mm,
                                   const cv::Mat& mask = cv::Mat());

// s = d0 / dt, the scale (relative to the initial box) of a target first seen at median depth
// d0 and now at dt, under a pinhole camera; nullopt unless both are known.
std::optional<float> DepthRatioScale(std::optional<float> d0_mm, std::optional<float> dt_mm);

}  // namespace rgbdbench::otr
