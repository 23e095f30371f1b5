#include "OtrTracker.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/Patch.h"
#include "preimage/PlyExport.h"

namespace rgbdbench::otr {

namespace {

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
    : params_(WithSharedValues(p)),
      scale_estimator_(params_.scale),
      segmenter_(params_.segmentation),
      presence_(params_.presence),
      occluder_(params_.occluder),
      snapshots_(params_.snapshots),
      redetector_(params_.redetection),
      box_shape_(params_.box_shape_max_change) {
    if (params_.features.use_color_names) {
        if (params_.color_names_path.empty()) {
            table_ = ColorNamesTable::Embedded();
        } else {
            try {
                table_ = std::make_shared<const ColorNamesTable>(
                    ColorNamesTable::Load(params_.color_names_path));
            } catch (const std::exception& e) {
                throw BadParameters(std::string("parameter 'color_names_path' for otr/otr: ") +
                                    e.what());
            }
        }
    }
    features_ = std::make_unique<FeatureExtractor>(params_.features, table_);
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

void OtrTracker::Learn(const Patch& patch, const std::vector<cv::Mat>& spectra,
                       const SegmentationResult* seg, bool first, const cv::Mat& projected) {
    const cv::Mat mask =
        LearningMask(g_.template_px, g_.map_size, patch.box, seg != nullptr ? seg->mask : cv::Mat(),
                     projected, params_.learning_mask);
    std::vector<cv::Mat> h = LearnConstrainedFilter(spectra, label_fft_, mask, params_.admm);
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
    centre_ =
        cv::Point2f(static_cast<float>(box.x + box.w / 2), static_cast<float>(box.y + box.h / 2));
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
    g_.region_px =
        cv::Size2f(g_.template_px.width / g_.rescale, g_.template_px.height / g_.rescale);
    FeatureOptions fo = features_->Options();
    fo.cell_px = g_.cell_px;
    features_ = std::make_unique<FeatureExtractor>(fo, table_);
    window_ = HannWindow(g_.map_size);
    label_fft_ = Fft(GaussianLabel(g_.map_size, params_.label_sigma_cells));

    detection_reliability_.clear();
    const Patch patch = Cut(rgb, depth, centre_, scale_);
    segmenter_ = ColorDepthSegmenter(params_.segmentation);
    segmenter_.Init(patch.rgb, patch.depth, patch.box);
    const SegmentationResult seg = segmenter_.Segment(patch.rgb, patch.depth, patch.box);
    Learn(patch, FeatureSpectra(patch), &seg, true);
    scale_estimator_ = ScaleEstimator(params_.scale);
    scale_estimator_.Init(rgb, centre_, base_size_, scale_, g_.region_px.width);
    presence_ = PresenceTest(params_.presence);
    occluder_ = OccluderCue(params_.occluder);
    occluder_.Reset(depth, cv::Rect2f(static_cast<float>(box.x), static_cast<float>(box.y),
                                      base_size_.width, base_size_.height));
    lost_frames_ = 0;
    reacquired_frame_ = 0;
    box_shape_.Reset();

    // The pre-image starts from the segmentation inside the initial box.
    preimage_.reset();
    preimage_state_ = PreimageState{};
    last_masks_ = LearningMasks{};
    last_masks_.segmentation = SegmentationInImage(seg, patch, centre_, scale_, rgb.size());
    const RgbdbenchIntrinsics& k = frame.intrinsics;
    if (params_.preimage && !depth.empty() && k.fx > 0 && k.fy > 0) {
        camera_ = preimage::PinholeCamera{static_cast<float>(k.fx), static_cast<float>(k.fy),
                                          static_cast<float>(k.cx), static_cast<float>(k.cy)};
        preimage_ = std::make_unique<preimage::Preimage>(params_.preimage_options);
        if (preimage_->Init(rgb, depth, camera_, last_masks_.segmentation, frame.frame_index))
            preimage_state_.aspect_ratio = preimage_->AspectRatio();
    }

    // rho_0: the first projection's aspect (the box's until the pre-image starts), or the box's.
    const bool from_projection =
        params_.snapshot_initial_aspect == OtrParameters::kInitialAspectProjection;
    snapshots_.Reset(from_projection && preimage_state_.aspect_ratio > 0
                         ? preimage_state_.aspect_ratio
                         : base_size_.width / base_size_.height);
    redetector_.Forget();
    initial_depth_mm_ =
        MedianDepthMm(depth,
                      cv::Rect2f(static_cast<float>(box.x), static_cast<float>(box.y),
                                 base_size_.width, base_size_.height),
                      params_.segmentation.depth_min_mm);
    frame_ = 0;
    failed_fits_ = 0;
    initialised_ = true;
}

OtrTracker::Candidates OtrTracker::Localise(const cv::Mat& rgb, const cv::Mat& depth) const {
    // At the last position and scale with the current filter; every N_R frames every snapshot
    // too, and the best one, if it beats the current filter, is a candidate.
    Candidates c;
    const Patch search = Cut(rgb, depth, centre_, scale_);
    c.spectra = FeatureSpectra(search);
    const float cell = g_.cell_px / g_.rescale * scale_;
    c.current.peak = FindPeak(WeightedResponse(c.spectra, filter_.spectra, filter_.weights));
    c.current.centre = centre_ + c.current.peak.displacement * cell;
    c.current.scale = scale_;
    if (params_.view_specific && snapshots_.EvaluationDue(frame_)) {
        const FilterChoice best = snapshots_.Evaluate(c.spectra, filter_, presence_.HistoryMean());
        if (best.index >= 0) {
            Localisation at;
            at.peak = best.peak;
            at.snapshot = best.index;
            at.centre = centre_ + best.peak.displacement * cell;
            at.scale = scale_;
            c.snapshot = at;
        }
    }
    return c;
}

OtrTracker::Localisation OtrTracker::Redetect(const cv::Mat& rgb, const cv::Mat& depth) {
    // One re-detection for every variant (FuCoLoT): the current filter and every snapshot,
    // zero-padded, over the region around the last confident position grown by alpha_s per
    // lost frame (clipped to the image and to max_factor template sides).
    detection_reliability_.clear();  // no search at the target's scale and window
    const float factor = redetector_.SearchFactor(lost_frames_);
    const float side = g_.region_px.width * scale_;
    const SearchRegion region =
        Redetector::RegionInImage(centre_, side, g_.map_size.width, factor, rgb.size());
    const cv::Size region_px(region.map.width * g_.cell_px, region.map.height * g_.cell_px);
    const cv::Mat patch_rgb =
        ExtractPatch(rgb, region.centre_px, region.size_px, region_px, PatchBorder::kReplicate);
    cv::Mat patch_depth;
    if (!depth.empty())
        patch_depth =
            ExtractPatch(depth, region.centre_px, region.size_px, region_px, PatchBorder::kZero);
    Localisation at;
    at.redetected = true;
    const FilterChoice choice =
        redetector_.Search(Fft(features_->Extract(patch_rgb, patch_depth)), filter_,
                           params_.view_specific ? &snapshots_ : nullptr, presence_.HistoryMean());
    at.snapshot = choice.index;
    at.peak = choice.peak;
    at.centre = region.centre_px + at.peak.displacement * (g_.cell_px / g_.rescale * scale_);
    at.scale = scale_;
    // FuCoLoT's second step: the scale (from depth, or the last one), then the winning filter
    // once more, windowed, at that scale, so that the presence test sees a response comparable
    // to tracking ones.
    if (params_.redetection.depth_ratio_scale) {
        const cv::Size2f box(base_size_.width * scale_, base_size_.height * scale_);
        const auto now_mm =
            MedianDepthMm(depth,
                          cv::Rect2f(at.centre.x - box.width / 2, at.centre.y - box.height / 2,
                                     box.width, box.height),
                          params_.segmentation.depth_min_mm);
        if (const auto s = DepthRatioScale(initial_depth_mm_, now_mm))
            at.scale = std::clamp(*s, min_scale_, max_scale_);
    }
    const FilterModel& winner =
        at.snapshot < 0 ? filter_ : snapshots_[static_cast<size_t>(at.snapshot)].model;
    const std::vector<float>& weights =
        at.snapshot < 0 ? filter_.weights
                        : snapshots_.WeightsOf(static_cast<size_t>(at.snapshot), filter_);
    const Patch again = Cut(rgb, depth, at.centre, at.scale);
    at.peak = FindPeak(WeightedResponse(FeatureSpectra(again), winner.spectra, weights));
    at.peak.value = snapshots_.InCurrentUnits(at.snapshot, at.peak.value, presence_.HistoryMean());
    at.centre += at.peak.displacement * (g_.cell_px / g_.rescale * at.scale);
    return at;
}

void OtrTracker::EstimateScale(const cv::Mat& rgb, Localisation& at) const {
    at.scale =
        std::clamp(scale_ * scale_estimator_.Estimate(rgb, at.centre, scale_, &at.scale_samples),
                   min_scale_, max_scale_);
    at.scale_kept = at.scale == scale_;
}

FrameEvidence OtrTracker::Measure(const Localisation& at, const Patch& here,
                                  const SegmentationResult& seg, const cv::Mat& depth) const {
    FrameEvidence e;
    e.was_lost = at.redetected;
    if (params_.rules.use_presence_test)
        e.cues = presence_.Measure(at.peak.value, seg.box_area_ratio);
    // The occluder cue, at the box reported (or re-detected) this frame.
    const cv::Size2f size(base_size_.width * at.scale, base_size_.height * at.scale);
    const cv::Rect2f box(at.centre.x - size.width / 2, at.centre.y - size.height / 2, size.width,
                         size.height);
    if (params_.rules.use_occluder_cue) e.occluder_ratio = occluder_.Measure(depth, box);
    e.failed_fits = failed_fits_;  // up to the last frame (this frame's fit comes after)
    const FrameRules& rules = params_.rules;
    // Whether a re-detected place is at the target's depth (recovery_ratio_at_target_depth):
    // the depth of its segmented pixels, as the reference is taken.
    if (at.redetected && rules.recovery_ratio_at_target_depth > 0)
        e.at_target_depth = occluder_.AtReferenceDepth(here.depth, here.box, seg.mask);
    // Whether the place's segmented pixels lie out of the target's reach in depth, read only
    // where a rule would act on it: a tracked box where the rest of lost_after_failed_fits
    // holds (with a reach), a re-detection at the target's depth (RecoveryNeedsReach).
    const bool reach_asked =
        at.redetected ? e.at_target_depth && RecoveryNeedsReach(rules)
                      : rules.use_presence_test && rules.lost_after_failed_fits > 0 &&
                            rules.lost_after_failed_fits_reach_mm > 0 && e.cues.response_cue &&
                            failed_fits_ >= rules.lost_after_failed_fits;
    if (reach_asked)
        e.out_of_reach = !occluder_.WithinReach(here.depth, here.box, seg.mask,
                                                rules.lost_after_failed_fits_reach_mm,
                                                rules.lost_after_failed_fits_reach_growth_mm);
    // Behind the target? A re-detected place: the depth at the box's centre (the gate's rule,
    // with the margin grown while lost). A tracked one: the depth of its segmented pixels where
    // it has any (the reference's own rule, OccluderCue::Advance), so that the box of a turning
    // or thin target, whose centre may fall on the background beside it, is not put behind it.
    if (at.redetected && params_.rules.redetection_needs_target_depth)
        e.behind = occluder_.Behind(depth, box);
    else if (!at.redetected && params_.rules.tracked_behind != FrameRules::kTrackedBehindIgnored)
        e.behind = occluder_.Behind(here.depth, here.box, seg.mask);
    return e;
}

OtrTracker::Examination OtrTracker::Examine(const cv::Mat& rgb, const cv::Mat& depth,
                                            Localisation at) const {
    Examination x;
    at.centre.x = std::clamp(at.centre.x, 0.0f, static_cast<float>(rgb.cols - 1));
    at.centre.y = std::clamp(at.centre.y, 0.0f, static_cast<float>(rgb.rows - 1));
    if (!at.redetected) EstimateScale(rgb, at);
    x.here = Cut(rgb, depth, at.centre, at.scale);
    x.seg = segmenter_.Segment(x.here.rgb, x.here.depth, x.here.box);
    x.evidence = Measure(at, x.here, x.seg, depth);
    x.verdict = JudgeFrame(x.evidence, params_.presence, params_.rules);
    x.at = std::move(at);
    return x;
}

void OtrTracker::Accept(const Localisation& at) {
    // The snapshot that localised the target becomes the current filter (after a re-detection:
    // keep the filter that found it, which the reference loses, docs/otr.md, "The paper's, and
    // ours").
    if (at.snapshot >= 0) AdoptSnapshot(at.snapshot);
    lost_frames_ = 0;
    centre_ = at.centre;
    scale_ = at.scale;
}

cv::Mat OtrTracker::FitPreimage(const RgbdbenchFrame& frame, const cv::Mat& rgb,
                                const cv::Mat& depth, preimage::PreimageStep& step) {
    if (preimage_ == nullptr) return cv::Mat();
    if (!preimage_->Initialised()) {  // the first frame had no usable depth
        if (preimage_->Init(rgb, depth, camera_, last_masks_.segmentation, frame.frame_index) &&
            snapshots_.Size() == 0 &&
            params_.snapshot_initial_aspect == OtrParameters::kInitialAspectProjection)
            snapshots_.Reset(preimage_->AspectRatio());  // rho_0 from the model now
    } else {
        step = preimage_->Track(rgb, depth, camera_, last_masks_.segmentation, centre_,
                                frame.frame_index);
    }
    last_masks_.preimage = step.projection.mask;
    preimage_state_.passed = step.fitted;
    preimage_state_.mask_used = step.mask_usable;
    preimage_state_.aspect_ratio = preimage_->AspectRatio();
    cv::Mat projected;  // patch coordinates
    if (step.mask_usable) {
        const cv::Size2f region(g_.region_px.width * scale_, g_.region_px.height * scale_);
        projected =
            ExtractPatch(step.projection.mask, centre_, region, g_.template_px, PatchBorder::kZero);
    }
    last_masks_.used_preimage = !projected.empty();
    return projected;
}

void OtrTracker::OfferSnapshot(const preimage::PreimageStep& step,
                               const std::vector<cv::Mat>& view_fft) {
    // "Pre-image successfully updated": the fit passed and its projection was usable, which
    // is also when rho_t (the projection's aspect) is this frame's. The caller has checked
    // that the frame is confident.
    snapshots_.Offer(filter_, preimage_state_.aspect_ratio, true, step.mask_usable, view_fft,
                     presence_.HistoryMean());
}

bool OtrTracker::HistoryKnown() const {
    // Without the presence test there is no history (and no typical peak to wait for); a
    // history shorter than the wait is waited for until it is full.
    const int wait = std::min(params_.snapshot_min_history_frames, params_.presence.history_frames);
    return !params_.rules.use_presence_test || presence_.HistorySize() >= static_cast<size_t>(wait);
}

void OtrTracker::AdoptSnapshot(int index) {
    // With own_reference the presence history is in the current filter's units: the snapshot
    // taking over brings its own, so the history is carried over into them.
    const float current_typical = presence_.HistoryMean();
    if (snapshots_.ConvertsUnits(index, current_typical))
        presence_.Rescale(snapshots_[static_cast<size_t>(index)].typical_peak / current_typical);
    snapshots_.Adopt(index, filter_, preimage_state_.aspect_ratio, current_typical);
}

RgbdbenchBox OtrTracker::BoxAt(float scale) const {
    const double w = base_size_.width * scale, h = base_size_.height * scale;
    return RgbdbenchBox{centre_.x - w / 2, centre_.y - h / 2, w, h};
}

TrackResult OtrTracker::Update(const RgbdbenchFrame& frame) {
    if (!initialised_) throw std::logic_error("otr: update before init");
    CheckFrame(frame);
    const cv::Mat rgb = RgbView(frame), depth = DepthView(frame);
    ++frame_;

    // Where the target is (tracked from the last position, or searched for while lost), its
    // scale there (not while lost: there is no target to measure), its segmentation, and the
    // frame's verdict: is it there, and what may learn from this frame.
    std::optional<Examination> x;
    std::vector<cv::Mat> search_spectra;
    if (lost_frames_ > 0) {
        x = Examine(rgb, depth, Redetect(rgb, depth));
    } else {
        Candidates c = Localise(rgb, depth);
        search_spectra = std::move(c.spectra);
        // A snapshot that beats the current filter takes over only from a frame it explains
        // with confidence, judged by the same presence test as tracking; else the current
        // filter's own localisation is judged.
        if (c.snapshot) {
            x = Examine(rgb, depth, *c.snapshot);
            if (params_.snapshot_takeover_needs_confidence && !x->verdict.confident) x.reset();
        }
        if (!x) x = Examine(rgb, depth, c.current);
    }
    const Localisation& at = x->at;
    const Patch& here = x->here;
    const SegmentationResult& seg = x->seg;
    const FrameVerdict& verdict = x->verdict;
    if (verdict.present && params_.rules.use_presence_test) presence_.Remember(at.peak.value);
    if (ReadsTheTargetsReach(params_.rules))
        occluder_.Follow(here.depth, here.box, seg.mask, verdict.present && !at.redetected,
                         params_.rules.lost_after_failed_fits_reach_mm,
                         params_.rules.lost_after_failed_fits_reach_growth_mm);
    occluder_.Advance(here.depth, here.box, verdict.confident, seg.mask);
    // Without confidence a winning snapshot still takes over here (the old rule), lost or not.
    if (!verdict.present && SnapshotTakesOver(at, verdict)) {
        AdoptSnapshot(at.snapshot);
        redetector_.Forget();
    }
    // The authors' snapshot at the loss of a target tracked (not just re-acquired) until now.
    const int after = params_.snapshot_at_loss_after_frames;
    if (!verdict.present && !at.redetected && params_.view_specific && params_.snapshot_at_loss &&
        (frame_ - reacquired_frame_ > after || frame_ <= after) && HistoryKnown()) {
        snapshots_.KeepAtLoss(filter_, preimage_state_.aspect_ratio, presence_.HistoryMean());
        redetector_.Forget();
    }

    preimage::PreimageStep pstep;
    preimage_state_.passed = preimage_state_.mask_used = false;
    last_masks_ = LearningMasks{};
    const float scale_before = scale_;
    if (verdict.present) {
        Accept(at);
        if (params_.channel_detection_reliability && !at.redetected)
            detection_reliability_ = DetectionReliability(search_spectra, filter_.spectra);
        // Found again: the target may be at another depth now, so its color and depth models
        // start again from this box (or, as the authors', the depth model only).
        if (at.redetected) reacquired_frame_ = frame_;
        if (at.redetected && params_.redetection_restarts_histograms) {
            if (params_.redetection_keeps_color_histograms)
                segmenter_.RestartDepth(here.rgb, here.depth, here.box);
            else segmenter_.Init(here.rgb, here.depth, here.box);
        }
        last_masks_.segmentation = SegmentationInImage(seg, here, centre_, scale_, rgb.size());
        // Fits only: a model started on this frame (the first frame had no depth) was not fitted.
        const bool had_model = preimage_ != nullptr && preimage_->Initialised();
        const cv::Mat projected = FitPreimage(frame, rgb, depth, pstep);
        // The fits that failed in a row (lost_after_failed_fits), counted from the frame after
        // the target was found: a re-detection, a passed fit or a restarted model starts the
        // count again.
        if (at.redetected || pstep.fitted || pstep.restarted) failed_fits_ = 0;
        else if (had_model) ++failed_fits_;
        redetector_.Forget();  // the current filter may change (and the snapshots)
        if (verdict.learn_filter) {
            const std::vector<cv::Mat> spectra = FeatureSpectra(here);
            // A snapshot is offered before or after this frame's update: nothing the offer
            // reads but the filter changes in Learn, and a stored one is copied then.
            const bool offer = params_.view_specific && verdict.confident && HistoryKnown();
            if (offer && params_.snapshot_before_update) OfferSnapshot(pstep, spectra);
            Learn(here, spectra, &seg, false, projected);
            if (offer && !params_.snapshot_before_update) OfferSnapshot(pstep, spectra);
            scale_estimator_.Update(rgb, centre_, scale_,
                                    at.scale_kept ? &at.scale_samples : nullptr);
        }
        if (verdict.learn_histograms) {
            // The authors' histograms learn from the projection while it is the learning mask.
            const bool from_projection = params_.foreground_from_projection && !projected.empty();
            segmenter_.Update(here.rgb, here.depth, here.box,
                              from_projection ? cv::Mat(projected != 0) : seg.mask);
        } else {
            segmenter_.ForgetDepthMotion();
        }
        if (params_.box_from_model == OtrParameters::kBoxShapeFromModel) {
            // The re-detected target may be at another depth and the restarted model is another
            // model: both change the projection without the target changing shape.
            if (at.redetected || pstep.restarted) box_shape_.Rebase();
            if (pstep.mask_usable)
                box_shape_.Observe(pstep.projection.box.width, pstep.projection.box.height,
                                   params_.box_previous_scale ? scale_before : scale_);
        }
    } else {
        ++lost_frames_;
        segmenter_.ForgetDepthMotion();
    }
    return Report(verdict, x->evidence, at, seg, pstep,
                  params_.box_previous_scale ? scale_before : scale_);
}

TrackResult OtrTracker::Report(const FrameVerdict& verdict, const FrameEvidence& evidence,
                               const Localisation& at, const SegmentationResult& seg,
                               const preimage::PreimageStep& pstep, float box_scale) const {
    // The model's box this frame (its projection's) when the fit passed.
    RgbdbenchBox box = BoxAt(box_scale);
    if (params_.box_from_model == OtrParameters::kBoxShapeFromModel) {
        const double w = box.w * box_shape_.WidthFactor(), h = box.h * box_shape_.HeightFactor();
        box = RgbdbenchBox{centre_.x - w / 2, centre_.y - h / 2, w, h};
    } else if (verdict.present && pstep.mask_usable) {
        const cv::Rect& m = pstep.projection.box;
        if (params_.box_from_model == OtrParameters::kBoxSizeFromModel)
            box = RgbdbenchBox{centre_.x - m.width / 2.0, centre_.y - m.height / 2.0,
                               static_cast<double>(m.width), static_cast<double>(m.height)};
        else if (params_.box_from_model == OtrParameters::kBoxFromModel)
            box = RgbdbenchBox{static_cast<double>(m.x), static_cast<double>(m.y),
                               static_cast<double>(m.width), static_cast<double>(m.height)};
    }
    TrackResult result = verdict.present ? TrackResult::At(box, evidence.cues.q)
                                         : TrackResult::Absent(evidence.cues.q);
    result.diagnostics = {{"peak_response", at.peak.value},
                          {"q_t", evidence.cues.q},
                          {"mask_area_ratio", seg.box_area_ratio},
                          {"occluder_ratio", evidence.occluder_ratio},
                          {"scale", at.scale},
                          {"learning", verdict.learn_filter ? 1.0 : 0.0}};
    if (params_.preimage) {
        // NaN (stored as null) where the pre-image did not run this frame.
        const bool ran = pstep.icp.inliers > 0;
        const double nan = std::nan("");
        result.diagnostics.insert(
            result.diagnostics.end(),
            {{"icp_error", ran ? pstep.icp.icp_error : nan},
             {"icp_rms_m", ran ? pstep.icp.rms_m : nan},
             {"icp_inliers", pstep.icp.inliers},
             {"icp_model_coverage", ran ? pstep.icp.model_coverage : nan},
             {"preimage_passed", preimage_state_.passed ? 1.0 : 0.0},
             {"surfel_count",
              preimage_ ? static_cast<double>(preimage_->Model().surfels.size()) : 0.0},
             {"aspect_ratio", preimage_state_.aspect_ratio},
             {"learning_mask", last_masks_.used_preimage && verdict.present ? 1.0 : 0.0},
             {"preimage_restarted", pstep.restarted ? 1.0 : 0.0}});
    }
    if (params_.view_specific) {
        // Which snapshot took over from the current filter this frame (its index in the set as
        // it was before), -1 when none did.
        const bool adopted = SnapshotTakesOver(at, verdict);
        result.diagnostics.insert(result.diagnostics.end(),
                                  {{"snapshot_count", static_cast<double>(snapshots_.Size())},
                                   {"redetecting", at.redetected ? 1.0 : 0.0},
                                   {"snapshot_adopted", adopted ? at.snapshot : -1.0}});
    }
    // Last, so that every other diagnostic keeps its place in the list.
    result.diagnostics.emplace_back("verdict_rule", static_cast<double>(verdict.rule));
    return result;
}

}  // namespace rgbdbench::otr
