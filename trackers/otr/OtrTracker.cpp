#include "OtrTracker.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/Patch.h"
#include "preimage/PlyExport.h"

namespace rgbdbench::otr {

namespace {

FeatureOptions MakeFeatureOptions(const OtrParameters& p) {
    FeatureOptions o;
    o.use_hog = p.use_hog;
    o.use_color_names = p.use_color_names;
    o.use_gray = p.use_gray;
    o.use_depth = p.use_depth_channel;
    o.depth_range_mm = p.depth_channel_range_mm;
    return o;
}

ScaleOptions MakeScaleOptions(const OtrParameters& p) {
    ScaleOptions o;
    o.scales = p.scale_count;
    o.step = p.scale_step;
    o.sigma_factor = p.scale_sigma_factor;
    o.model_max_area_px = p.scale_model_max_area_px;
    o.learning_rate = p.scale_learning_rate;
    o.lambda = p.scale_lambda;
    o.cell_px = p.scale_cell_px;
    return o;
}

SegmentationOptions MakeSegmentationOptions(const OtrParameters& p) {
    SegmentationOptions o;
    o.color_bins = p.color_bins;
    o.color_learning_rate = p.color_learning_rate;
    o.use_depth = p.use_depth_prior;
    o.depth_bins = p.depth_bins;
    o.depth_bin_mm = p.depth_bin_mm;
    o.depth_min_mm = p.depth_min_mm;
    o.depth_fg_window_sigma_bins = p.depth_fg_window_sigma_bins;
    o.depth_fg_learning_rate = p.depth_fg_learning_rate;
    o.depth_bg_learning_rate = p.depth_bg_learning_rate;
    o.histogram_regulariser = p.histogram_regulariser;
    o.location_prior_min = p.location_prior_min;
    o.location_prior_max = p.location_prior_max;
    o.area_px = p.segmentation_area_px;
    o.mrf_max_iterations = p.mrf_max_iterations;
    o.mrf_convergence = p.mrf_convergence;
    return o;
}

OccluderOptions MakeOccluderOptions(const OtrParameters& p) {
    OccluderOptions o;
    o.margin_mm = p.occluder_margin_mm;
    o.margin_growth_mm = p.occluder_margin_growth_mm;
    o.reference_fraction = p.occluder_reference_fraction;
    o.min_depth_mm = p.depth_min_mm;
    return o;
}

PresenceOptions MakePresenceOptions(const OtrParameters& p) {
    PresenceOptions o;
    o.history_frames = p.presence_history_frames;
    o.ratio_threshold = p.presence_ratio_threshold;
    o.area_ratio_threshold = p.presence_area_ratio_threshold;
    o.lost_needs_both_cues = p.presence_lost_needs_both_cues;
    o.recovery_needs_both_cues = p.redetection_needs_both_cues;
    return o;
}

preimage::PreimageOptions MakePreimageOptions(const OtrParameters& p) {
    preimage::PreimageOptions o;
    o.depth.bilateral_sigma_space_px = p.preimage_bilateral_sigma_space_px;
    o.depth.bilateral_sigma_depth_m = p.preimage_bilateral_sigma_depth_m;
    o.depth.bilateral_radius_px = p.preimage_bilateral_radius_px;
    o.depth.min_depth_m = p.depth_min_mm / 1000.0f;
    o.depth.max_depth_jump_m = p.preimage_normal_max_depth_jump_m;
    o.depth.pyramid_levels = p.icp_pyramid_levels;
    o.icp.iterations = {p.icp_iterations_fine, p.icp_iterations_middle, p.icp_iterations_coarse};
    o.icp.max_distance_m = p.icp_max_distance_m;
    o.icp.max_normal_angle_deg = p.icp_max_normal_angle_deg;
    o.icp.use_photometric = p.icp_use_photometric;
    o.icp.geometric_weight = p.icp_geometric_weight;
    o.icp.error_threshold = p.icp_error_threshold;
    o.icp.min_inliers = p.icp_min_inliers;
    o.icp.min_inlier_ratio = p.icp_min_inlier_ratio;
    o.icp.min_confidence = p.surfel_stable_confidence;
    o.icp.min_inliers_kept = p.icp_min_inliers_kept;
    o.icp.fine_stride_px = p.icp_fine_stride_px;
    o.icp.convergence_m = p.icp_convergence_m;
    o.icp.convergence_rad = p.icp_convergence_rad;
    o.icp.degenerate_eigenvalue_ratio = p.icp_degenerate_eigenvalue_ratio;
    o.icp.max_splat_px = p.surfel_max_splat_px;
    o.fusion.max_splat_px = p.surfel_max_splat_px;
    o.restart_after_failures = p.preimage_restart_after_failures;
    o.restart_min_pixels_per_surfel = p.preimage_restart_min_pixels_per_surfel;
    o.fusion.search_radius_px = p.fusion_search_radius_px;
    o.fusion.max_depth_delta_m = p.fusion_max_depth_delta_m;
    o.fusion.max_normal_angle_deg = p.fusion_max_normal_angle_deg;
    o.fusion.confidence_sigma = p.fusion_confidence_sigma;
    o.fusion.min_abs_normal_z = p.fusion_min_abs_normal_z;
    o.fusion.growth_radius_px = p.fusion_growth_radius_px;
    o.fusion.stable_confidence = p.surfel_stable_confidence;
    o.fusion.clean_after_frames = p.surfel_clean_after_frames;
    o.projection.min_confidence = p.surfel_stable_confidence;
    o.projection.dilation_px = p.projection_dilation_px;
    o.min_mask_area_px = p.projection_min_area_px;
    o.crop_margin_px = p.preimage_crop_margin_px;
    o.max_depth_from_median_m = p.preimage_max_depth_from_median_m;
    return o;
}

ViewSnapshotOptions MakeSnapshotOptions(const OtrParameters& p) {
    ViewSnapshotOptions o;
    o.aspect_threshold = p.snapshot_aspect_threshold;
    o.evaluation_interval_frames = p.snapshot_evaluation_interval_frames;
    o.max_count = p.snapshot_max_count;
    return o;
}

RedetectionOptions MakeRedetectionOptions(const OtrParameters& p) {
    RedetectionOptions o;
    o.growth = p.redetection_growth;
    // With view_specific the region is clipped to the image, which bounds it.
    o.max_factor = p.view_specific ? std::numeric_limits<float>::infinity()
                                   : p.redetection_max_factor;
    return o;
}

// Divides by the sum (unless it is not positive).
void NormaliseToSumOne(std::vector<float>& w) {
    float sum = 0;
    for (const float v : w) sum += v;
    for (auto& v : w) v /= sum > 0 ? sum : 1.0f;
}

// The frame's pixels without copying (rows step by the strides).
cv::Mat RgbView(const RgbdbenchFrame& f) {
    return cv::Mat(f.height, f.width, CV_8UC3, const_cast<uint8_t*>(f.rgb),
                   static_cast<size_t>(f.rgb_stride_bytes));
}
cv::Mat DepthView(const RgbdbenchFrame& f) {
    if (f.depth == nullptr) return cv::Mat();
    return cv::Mat(f.height, f.width, CV_16UC1, const_cast<uint16_t*>(f.depth),
                   static_cast<size_t>(f.depth_stride_bytes));
}

void CheckFrame(const RgbdbenchFrame& f) {
    if (f.rgb == nullptr || f.width < 8 || f.height < 8)
        throw std::invalid_argument("otr: frame without colour or smaller than 8x8");
}

}  // namespace

OtrTracker::OtrTracker(const std::string& parameters_json)
    : OtrTracker(ParseOtrParameters(parameters_json)) {}

OtrTracker::OtrTracker(const OtrParameters& p)
    : params_(p),
      scale_estimator_(MakeScaleOptions(p)),
      segmenter_(MakeSegmentationOptions(p)),
      presence_(MakePresenceOptions(p)),
      occluder_(MakeOccluderOptions(p)),
      snapshots_(MakeSnapshotOptions(p)),
      redetector_(MakeRedetectionOptions(p)) {
    if (p.use_color_names) {
        if (p.color_names_path.empty()) {
            table_ = ColorNamesTable::Embedded();
        } else {
            try {
                table_ = std::make_shared<const ColorNamesTable>(
                    ColorNamesTable::Load(p.color_names_path));
            } catch (const std::exception& e) {
                throw BadParameters(std::string("parameter 'color_names_path' for otr/otr: ") +
                                    e.what());
            }
        }
    }
    features_ = std::make_unique<FeatureExtractor>(MakeFeatureOptions(p), table_);
    admm_.lambda = p.admm_lambda;
    admm_.mu0 = p.admm_mu0;
    admm_.beta = p.admm_beta;
    admm_.mu_max = p.admm_mu_max;
    admm_.iterations = p.admm_iterations;
}

OtrTracker::Patch OtrTracker::Cut(const cv::Mat& rgb, const cv::Mat& depth, cv::Point2f centre,
                                  float scale) const {
    Patch patch;
    const cv::Size2f region(g_.region_px.width * scale, g_.region_px.height * scale);
    patch.rgb = ExtractPatch(rgb, centre, region, g_.template_px, PatchBorder::kReplicate);
    if (!depth.empty())
        patch.depth = ExtractPatch(depth, centre, region, g_.template_px, PatchBorder::kZero);
    const float k = static_cast<float>(g_.template_px.width) / region.width;
    const cv::Size2f box(base_size_.width * scale * k, base_size_.height * scale * k);
    patch.box = cv::Rect2f((g_.template_px.width - box.width) / 2,
                           (g_.template_px.height - box.height) / 2, box.width, box.height);
    return patch;
}

std::vector<cv::Mat> OtrTracker::FeatureSpectra(const Patch& patch) const {
    std::vector<cv::Mat> channels = features_->Extract(patch.rgb, patch.depth);
    for (auto& c : channels) c = c.mul(window_);
    return Fft(channels);
}

OtrTracker::~OtrTracker() {
    if (params_.export_model_path.empty() || preimage_ == nullptr) return;
    try {
        preimage::WriteSurfelPly(params_.export_model_path, preimage_->Model());
    } catch (const std::exception& e) {
        std::cerr << "otr: " << e.what() << "\n";  // never throw from a destructor
    }
}

cv::Mat OtrTracker::SegmentationInImage(const SegmentationResult& seg, const Patch& patch,
                                        cv::Point2f centre, float scale, cv::Size image) const {
    cv::Mat in_box = cv::Mat::zeros(seg.mask.size(), CV_8U);
    const cv::Rect box = cv::Rect(patch.box) & cv::Rect(0, 0, in_box.cols, in_box.rows);
    in_box(box).setTo(255, seg.mask(box) != 0);
    const cv::Size2f region(g_.region_px.width * scale, g_.region_px.height * scale);
    return PatchMaskToImage(in_box, centre, region, image);
}

cv::Mat OtrTracker::LearningMask(const Patch& patch, const SegmentationResult* seg,
                                 const cv::Mat& projected) const {
    // The box in filter space, and the segmentation inside it.
    cv::Mat box_mask = cv::Mat::zeros(g_.template_px, CV_32F);
    const cv::Rect ibox = BoxPixels(patch.box, g_.template_px);
    box_mask(ibox).setTo(1.0f);
    cv::Mat box_small, mask_small;
    cv::resize(box_mask, box_small, g_.map_size, 0, 0, cv::INTER_AREA);
    box_small = box_small > 0.5f;
    box_small.convertTo(box_small, CV_32F, 1.0 / 255.0);
    if (projected.empty() && (seg == nullptr || !params_.use_segmentation_mask)) return box_small;
    cv::Mat m;
    if (!projected.empty())
        cv::Mat(projected != 0).convertTo(m, CV_32F, 1.0 / 255.0);
    else
        seg->mask.convertTo(m, CV_32F);
    m = m.mul(box_mask);
    cv::resize(m, mask_small, g_.map_size, 0, 0, cv::INTER_AREA);
    mask_small = mask_small > 0.5f;
    mask_small.convertTo(mask_small, CV_32F, 1.0 / 255.0);
    const double box_cells = std::max(1.0, cv::sum(box_small)[0]);
    if (cv::sum(mask_small)[0] < params_.mask_min_area_ratio * box_cells) return box_small;
    return mask_small;
}

void OtrTracker::Learn(const Patch& patch, const SegmentationResult* seg, bool first,
                       const cv::Mat& projected) {
    const std::vector<cv::Mat> spectra = FeatureSpectra(patch);
    const cv::Mat mask = LearningMask(patch, seg, projected);
    std::vector<cv::Mat> h = LearnConstrainedFilter(spectra, label_fft_, mask, admm_);
    std::vector<float> w = ChannelReliability(spectra, h);
    if (detection_reliability_.size() == w.size()) {
        for (size_t d = 0; d < w.size(); ++d) w[d] *= detection_reliability_[d];
        NormaliseToSumOne(w);
    }
    if (first) {
        filter_.spectra = std::move(h);
        filter_.weights = std::move(w);
        return;
    }
    Blend(filter_.spectra, h, params_.filter_learning_rate);
    const float r = params_.channel_weight_learning_rate;
    std::vector<float>& weights = filter_.weights;
    for (size_t d = 0; d < weights.size(); ++d) weights[d] = (1 - r) * weights[d] + r * w[d];
    NormaliseToSumOne(weights);
}

void OtrTracker::Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) {
    CheckFrame(frame);
    if (!(box.w >= 1 && box.h >= 1) || !std::isfinite(box.x) || !std::isfinite(box.y))
        throw std::invalid_argument("otr: initial box must be finite with w, h >= 1");
    const cv::Mat rgb = RgbView(frame), depth = DepthView(frame);
    centre_ = cv::Point2f(static_cast<float>(box.x + box.w / 2), static_cast<float>(box.y + box.h / 2));
    base_size_ = cv::Size2f(static_cast<float>(box.w), static_cast<float>(box.h));
    scale_ = 1.0f;
    min_scale_ = std::max(4.0f / base_size_.width, 4.0f / base_size_.height);
    max_scale_ = std::min(frame.width / base_size_.width, frame.height / base_size_.height);
    max_scale_ = std::max(max_scale_, 1.0f);

    // Template geometry (CSR-DCF).
    const float pad = params_.padding * std::sqrt(base_size_.area());
    const float side = std::floor((base_size_.width + pad + base_size_.height + pad) / 2);
    g_.rescale = std::min(1.0f, params_.template_size_px / side);
    const float area = base_size_.area() * g_.rescale * g_.rescale;
    g_.cell_px = std::min(params_.max_cell_px,
                          std::max(1, static_cast<int>(std::ceil(area / params_.cell_area_px))));
    const int cells = std::max(4, static_cast<int>(std::floor(side * g_.rescale / g_.cell_px)));
    g_.map_size = cv::Size(cells, cells);
    g_.template_px = cv::Size(cells * g_.cell_px, cells * g_.cell_px);
    g_.region_px = cv::Size2f(g_.template_px.width / g_.rescale, g_.template_px.height / g_.rescale);
    FeatureOptions fo = features_->Options();
    fo.cell_px = g_.cell_px;
    features_ = std::make_unique<FeatureExtractor>(fo, table_);
    window_ = HannWindow(g_.map_size);
    label_fft_ = Fft(GaussianLabel(g_.map_size, params_.label_sigma_cells));

    detection_reliability_.clear();
    const Patch patch = Cut(rgb, depth, centre_, scale_);
    segmenter_ = ColourDepthSegmenter(MakeSegmentationOptions(params_));
    segmenter_.Init(patch.rgb, patch.depth, patch.box);
    const SegmentationResult seg = segmenter_.Segment(patch.rgb, patch.depth, patch.box);
    Learn(patch, &seg, true);
    scale_estimator_ = ScaleEstimator(MakeScaleOptions(params_));
    scale_estimator_.Init(rgb, centre_, base_size_, scale_);
    presence_ = PresenceTest(MakePresenceOptions(params_));
    occluder_ = OccluderCue(MakeOccluderOptions(params_));
    occluder_.Reset(depth, cv::Rect2f(static_cast<float>(box.x), static_cast<float>(box.y),
                                      base_size_.width, base_size_.height));
    lost_frames_ = 0;

    // The pre-image starts from the segmentation inside the initial box.
    preimage_.reset();
    preimage_state_ = PreimageState{};
    last_masks_ = LearningMasks{};
    last_masks_.segmentation = SegmentationInImage(seg, patch, centre_, scale_, rgb.size());
    const RgbdbenchIntrinsics& k = frame.intrinsics;
    if (params_.preimage && !depth.empty() && k.fx > 0 && k.fy > 0) {
        camera_ = preimage::PinholeCamera{static_cast<float>(k.fx), static_cast<float>(k.fy),
                                          static_cast<float>(k.cx), static_cast<float>(k.cy)};
        preimage_ = std::make_unique<preimage::Preimage>(MakePreimageOptions(params_));
        if (preimage_->Init(rgb, depth, camera_, last_masks_.segmentation, frame.frame_index))
            preimage_state_.aspect_ratio = preimage_->AspectRatio();
    }

    // rho_0: the first projection's aspect (the box's until the pre-image starts).
    snapshots_.Reset(preimage_state_.aspect_ratio > 0 ? preimage_state_.aspect_ratio
                                                      : base_size_.width / base_size_.height);
    redetector_.Forget();
    initial_depth_mm_ = MedianDepthMm(depth, cv::Rect2f(static_cast<float>(box.x),
                                                        static_cast<float>(box.y),
                                                        base_size_.width, base_size_.height),
                                      params_.depth_min_mm);
    frame_ = 0;
    initialised_ = true;
}

OtrTracker::Redetection OtrTracker::Redetect(const cv::Mat& rgb, const cv::Mat& depth) {
    const float factor = redetector_.SearchFactor(lost_frames_);
    const float side = g_.region_px.width * scale_;
    const SearchRegion region =
        params_.view_specific
            ? Redetector::RegionInImage(centre_, side, g_.map_size.width, factor, rgb.size())
            : Redetector::SquareRegion(centre_, side, g_.map_size.width, factor);
    const cv::Size region_px(region.map.width * g_.cell_px, region.map.height * g_.cell_px);
    const cv::Mat patch_rgb =
        ExtractPatch(rgb, region.centre_px, region.size_px, region_px, PatchBorder::kReplicate);
    cv::Mat patch_depth;
    if (!depth.empty())
        patch_depth =
            ExtractPatch(depth, region.centre_px, region.size_px, region_px, PatchBorder::kZero);
    Redetection r;
    r.choice = redetector_.Search(Fft(features_->Extract(patch_rgb, patch_depth)), filter_,
                                  params_.view_specific ? &snapshots_ : nullptr);
    r.centre = region.centre_px + r.choice.peak.displacement * (g_.cell_px / g_.rescale * scale_);
    r.scale = scale_;
    if (!params_.view_specific) return r;

    // FuCoLoT's second step: the scale from depth, then the winning filter once more, windowed,
    // at that scale, so that the presence test sees a response comparable to tracking ones.
    const cv::Size2f box(base_size_.width * scale_, base_size_.height * scale_);
    const auto now_mm = MedianDepthMm(
        depth, cv::Rect2f(r.centre.x - box.width / 2, r.centre.y - box.height / 2, box.width,
                          box.height),
        params_.depth_min_mm);
    if (const auto s = DepthRatioScale(initial_depth_mm_, now_mm))
        r.scale = std::clamp(*s, min_scale_, max_scale_);
    const FilterModel& winner = r.choice.index < 0
                                    ? filter_
                                    : snapshots_[static_cast<size_t>(r.choice.index)].model;
    const Patch again = Cut(rgb, depth, r.centre, r.scale);
    r.choice.peak =
        FindPeak(WeightedResponse(FeatureSpectra(again), winner.spectra, winner.weights));
    r.centre += r.choice.peak.displacement * (g_.cell_px / g_.rescale * r.scale);
    return r;
}

void OtrTracker::OfferSnapshot(const preimage::PreimageStep& step) {
    // "Pre-image successfully updated": the fit passed and its projection was usable, which
    // is also when rho_t (the projection's aspect) is this frame's.
    snapshots_.Offer(filter_, preimage_state_.aspect_ratio, true, step.mask_usable);
}

RgbdbenchBox OtrTracker::CurrentBox() const {
    const double w = base_size_.width * scale_, h = base_size_.height * scale_;
    return RgbdbenchBox{centre_.x - w / 2, centre_.y - h / 2, w, h};
}

TrackResult OtrTracker::Update(const RgbdbenchFrame& frame) {
    if (!initialised_) throw std::logic_error("otr: update before init");
    CheckFrame(frame);
    const cv::Mat rgb = RgbView(frame), depth = DepthView(frame);
    ++frame_;

    const bool redetecting = lost_frames_ > 0;
    Peak peak;
    float scale = scale_;
    cv::Point2f centre;
    int redetected_snapshot = -1;
    if (!redetecting) {
        // Localisation at the last position and scale; every N_R frames with every snapshot
        // too, and a winning snapshot becomes the current filter.
        const Patch search = Cut(rgb, depth, centre_, scale_);
        const std::vector<cv::Mat> spectra = FeatureSpectra(search);
        if (params_.view_specific && snapshots_.EvaluationDue(frame_)) {
            const FilterChoice best = snapshots_.Evaluate(spectra, filter_);
            if (best.index >= 0)
                snapshots_.Adopt(best.index, filter_, preimage_state_.aspect_ratio);
            peak = best.peak;
        } else {
            peak = FindPeak(WeightedResponse(spectra, filter_.spectra, filter_.weights));
        }
        if (params_.channel_detection_reliability)
            detection_reliability_ = DetectionReliability(spectra, filter_.spectra);
        centre = centre_ + peak.displacement * (g_.cell_px / g_.rescale * scale_);
    } else {
        detection_reliability_.clear();  // no search at the target's scale and window
        const Redetection r = Redetect(rgb, depth);
        peak = r.choice.peak;
        centre = r.centre;
        scale = r.scale;
        redetected_snapshot = r.choice.index;
    }
    centre.x = std::clamp(centre.x, 0.0f, static_cast<float>(frame.width - 1));
    centre.y = std::clamp(centre.y, 0.0f, static_cast<float>(frame.height - 1));

    // Scale (not while lost: there is no target to measure), then segmentation there.
    cv::Mat scale_samples;  // at (centre, scale_): reused by the update if the scale stays
    if (!redetecting)
        scale = std::clamp(scale_ * scale_estimator_.Estimate(rgb, centre, scale_, &scale_samples),
                           min_scale_, max_scale_);
    const bool scale_kept = !redetecting && scale == scale_;
    const Patch here = Cut(rgb, depth, centre, scale);
    const SegmentationResult seg = segmenter_.Segment(here.rgb, here.depth, here.box);

    // The occluder cue, at the box reported (or re-detected) this frame.
    const cv::Size2f size(base_size_.width * scale, base_size_.height * scale);
    const cv::Rect2f box(centre.x - size.width / 2, centre.y - size.height / 2, size.width,
                         size.height);
    const float occluder = params_.use_occluder_cue ? occluder_.Measure(depth, box) : 0.0f;
    const bool covered = occluder > params_.occluder_ratio_threshold;
    const bool hidden = occluder > params_.occluder_hidden_ratio;
    PresenceDecision decision;
    if (params_.use_presence_test)
        decision = redetecting ? presence_.DecideRecovery(peak.value, seg.box_area_ratio, hidden)
                               : presence_.Decide(peak.value, seg.box_area_ratio, hidden);
    // Present but doubtful: report the target, and learn the filter (and scale, snapshots)
    // from this frame only when no cue fires; the segmentation's histograms are not learnt
    // while something is in front (they would learn the occluder).
    const bool doubtful = params_.freeze_learning_on_response_cue && decision.response_cue;
    const bool frozen = doubtful || covered ||
                        (params_.freeze_learning_on_area_cue && decision.area_cue);
    // The target's depth is taken again only where it is seen, segmented and responds like
    // itself, with nothing in front.
    occluder_.Advance(here.depth, here.box,
                      decision.present && !covered && !decision.response_cue &&
                          !decision.area_cue,
                      seg.mask);
    TrackResult result;
    preimage::PreimageStep pstep;
    preimage_state_.passed = preimage_state_.mask_used = false;
    last_masks_ = LearningMasks{};
    if (decision.present) {
        if (redetecting && params_.view_specific) {
            // Keep the filter that found the target (the reference loses it, ALGORITHM.md
            // section 6). The target may be at another depth now: its colour and depth models
            // start again from this box (the segmenter rebuilds both together).
            if (redetected_snapshot >= 0)
                snapshots_.Adopt(redetected_snapshot, filter_, preimage_state_.aspect_ratio);
            segmenter_.Init(here.rgb, here.depth, here.box);
        }
        lost_frames_ = 0;
        centre_ = centre;
        scale_ = scale;
        cv::Mat projected;  // patch coordinates
        last_masks_.segmentation = SegmentationInImage(seg, here, centre_, scale_, rgb.size());
        if (preimage_ != nullptr) {
            if (!preimage_->Initialised()) {  // the first frame had no usable depth
                if (preimage_->Init(rgb, depth, camera_, last_masks_.segmentation,
                                    frame.frame_index) &&
                    snapshots_.Size() == 0)
                    snapshots_.Reset(preimage_->AspectRatio());  // rho_0 from the model now
            } else {
                pstep = preimage_->Track(rgb, depth, camera_, last_masks_.segmentation, centre_,
                                        frame.frame_index);
            }
            last_masks_.preimage = pstep.projection.mask;
            preimage_state_.passed = pstep.fitted;
            preimage_state_.mask_used = pstep.mask_usable;
            preimage_state_.aspect_ratio = preimage_->AspectRatio();
            if (pstep.mask_usable) {
                const cv::Size2f region(g_.region_px.width * scale_, g_.region_px.height * scale_);
                projected = ExtractPatch(pstep.projection.mask, centre_, region, g_.template_px,
                                         PatchBorder::kZero);
            }
            last_masks_.used_preimage = !projected.empty();
        }
        redetector_.Forget();  // the current filter may change (and the snapshots)
        if (!frozen) {
            Learn(here, &seg, false, projected);
            if (params_.view_specific) OfferSnapshot(pstep);
            scale_estimator_.Update(rgb, centre_, scale_, scale_kept ? &scale_samples : nullptr);
        }
        if (!doubtful && !covered) segmenter_.Update(here.rgb, here.depth, here.box);
        result = TrackResult::At(CurrentBox(), decision.q);
    } else {
        ++lost_frames_;
        result = TrackResult::Absent(decision.q);
    }
    result.diagnostics = {{"peak_response", peak.value},
                          {"q_t", decision.q},
                          {"mask_area_ratio", seg.box_area_ratio},
                          {"occluder_ratio", occluder},
                          {"scale", scale},
                          {"learning", decision.present && !frozen ? 1.0 : 0.0}};
    if (params_.preimage) {
        // NaN (stored as null) where the pre-image did not run this frame.
        const bool ran = pstep.icp.inliers > 0;
        const double nan = std::nan("");
        result.diagnostics.insert(
            result.diagnostics.end(),
            {{"icp_error", ran ? pstep.icp.icp_error : nan},
             {"icp_rms_m", ran ? pstep.icp.rms_m : nan},
             {"icp_inliers", pstep.icp.inliers},
             {"preimage_passed", preimage_state_.passed ? 1.0 : 0.0},
             {"surfel_count", preimage_ ? static_cast<double>(preimage_->Model().surfels.size()) : 0.0},
             {"aspect_ratio", preimage_state_.aspect_ratio},
             {"learning_mask", last_masks_.used_preimage && decision.present ? 1.0 : 0.0}});
    }
    if (params_.view_specific)
        result.diagnostics.insert(result.diagnostics.end(),
                                  {{"snapshot_count", static_cast<double>(snapshots_.Size())},
                                   {"redetecting", redetecting ? 1.0 : 0.0}});
    return result;
}

}  // namespace rgbdbench::otr
