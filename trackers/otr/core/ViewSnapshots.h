// OTR's view-specific DCFs (Kart et al., CVPR 2019, section 3.3; docs/otr.md): a set
// of frozen copies ("snapshots") of the current filter, each stored when the target's aspect
// ratio rho = w/h (of the box fitted on the projected pre-image) has moved more than tau_rho
// away from the aspect of the last snapshot. Every N_R frames all snapshots and the current
// filter are correlated at the predicted position; a winning snapshot becomes the current
// filter, and the filter it replaces joins the set (as in the authors' code, so no view learnt
// so far is forgotten). The set also supplies the filters that re-detection tries.
//
// Invariant: Size() <= options.max_count when max_count > 0; snapshots are never blended.
#pragma once

#include <cstddef>
#include <vector>

#include "CorrelationFilter.h"
#include "FilterModel.h"

namespace rgbdbench::otr {

struct ViewSnapshotOptions {
    float aspect_threshold = 0.20f;      // tau_rho: |rho_0 - rho_t| above it stores a snapshot
    int evaluation_interval_frames = 5;  // N_R: frames between evaluations of all snapshots
    // Ours, not the paper's: at most this many snapshots (0: unbounded). A full set replaces
    // the snapshot whose aspect is nearest the newcomer's: the view it most nearly repeats.
    // It bounds the cost of evaluation and re-detection, both linear in the set size; the
    // paper reports ~4 per sequence on PTB, and every adopted snapshot also returns the filter
    // it replaced to the set.
    int max_count = 10;
    // Ours: a view is not stored again. A candidate is a near copy when a kept snapshot finds
    // the frame's target (its training features) with a peak of at least this fraction of the
    // current filter's: that view is kept already (0: no such check).
    float near_copy_ratio = 0.9f;
    // Ours: every filter's response is judged against that filter's own typical peak on the
    // target (a snapshot's: the presence test's mean when it was stored), not against the
    // current filter's. Choosing among several filters by their raw maxima favours whichever
    // filter peaks higher everywhere, background included, and its peak then passes the
    // presence test more easily; in the current filter's units (peak x current typical /
    // the snapshot's typical) a snapshot must explain the view as well as the current filter
    // explains its own. false: raw peaks (the authors' rule). Default true: measured on three
    // seeds of the rendered suite (docs/results.md).
    bool own_reference = true;
    // The authors' rule: a snapshot is only its filter; every filter is scored with the current
    // filter's channel weights, and an adopted snapshot takes them over
    // (tracker_find_best_filter.m weighs every candidate by tracker.chann_w and assigns only
    // tracker.H). false: each snapshot keeps the weights it was stored with (ours).
    bool current_weights = false;
    // Ours: an adopted snapshot leaves the set, since the current filter is now that view; the
    // filter it replaces joins the set as before. Kept in the set (false, the authors' rule),
    // it is compared at every evaluation with the filter that learns from it, and with
    // own_reference its typical peak, fixed when it was stored, is set against a presence
    // history that follows the copy's (higher) peaks: the frozen copy then wins again and
    // again, every N_R frames, and each time the learnt filter is shelved beside it. With it,
    // re-detection always tries the current filter too (RedetectionOptions::snapshots_only).
    bool adoption_moves = false;
};

struct ViewSnapshot {
    FilterModel model;
    float aspect = 0;        // rho = w/h of the target when stored
    float typical_peak = 0;  // the presence test's mean peak when stored (0: unknown)
};

// The result of correlating several filters with one patch: which one has the highest
// response maximum and its peak. index -1 is the current filter, >= 0 a snapshot. With
// own_reference, peak.value is in the current filter's units (ViewSnapshots::InCurrentUnits).
struct FilterChoice {
    int index = -1;
    Peak peak;
};

class ViewSnapshots {
public:
    explicit ViewSnapshots(ViewSnapshotOptions options = {});

    // A new sequence: no snapshots; rho_0 = initial_aspect.
    void Reset(float initial_aspect);

    // The creation rule: stores a copy of current (with aspect) when the target was tracked
    // with confidence (present, no cue fired), the pre-image fit passed,
    // |rho_0 - aspect| > tau_rho and, given the frame's features view_fft (windowed, the map
    // size), the view is not a near copy of a kept one (IsNearCopy); then rho_0 <- aspect.
    // Returns whether it stored one.
    // typical_peak: the presence test's mean peak now (the current filter's typical response).
    bool Offer(const FilterModel& current, float aspect, bool confident, bool fit_passed,
               const std::vector<cv::Mat>& view_fft = {}, float typical_peak = 0);
    // The authors' snapshot at the loss (rgbd_plugin_process_frame.m 97-110): when a target
    // that was being tracked is lost, a copy of current joins the set whatever its aspect
    // (with aspect, the last known one, for the max_count rule); rho_0 stays.
    void KeepAtLoss(const FilterModel& current, float aspect, float typical_peak = 0);
    // Whether a kept snapshot finds the target in view_fft with a peak of at least
    // near_copy_ratio times current's (false when near_copy_ratio is 0 or the set is empty).
    bool IsNearCopy(const std::vector<cv::Mat>& view_fft, const FilterModel& current) const;

    // Whether frame (frames since initialisation, the first update is 1) is an evaluation
    // frame: every N_R-th frame, and only when there is a snapshot to compare with.
    bool EvaluationDue(int frame) const;

    // Correlates the current filter and every snapshot with the feature spectra of one patch
    // (windowed, the feature-map size) and returns the best, compared in the current
    // filter's units (InCurrentUnits; current_typical: the current filter's typical peak).
    // Ties keep the current filter.
    FilterChoice Evaluate(const std::vector<cv::Mat>& features_fft, const FilterModel& current,
                          float current_typical = 0) const;

    // Snapshot index's peak value in the current filter's units: value x current_typical /
    // the snapshot's typical peak when ConvertsUnits, else value.
    float InCurrentUnits(int index, float value, float current_typical) const;
    // Whether snapshot index's peaks are converted: own_reference, index a snapshot, and both
    // its typical peak and current_typical known (> 0).
    bool ConvertsUnits(int index, float current_typical) const;

    // Makes snapshot index the current filter: current becomes a copy of it (with
    // adoption_moves: it, and it leaves the set), and the filter it replaces (whose view is
    // current_aspect, its typical peak current_typical) joins the set.
    void Adopt(int index, FilterModel& current, float current_aspect, float current_typical = 0);

    // The channel weights snapshot i is scored with: its own, or with current_weights the
    // current filter's.
    const std::vector<float>& WeightsOf(std::size_t i, const FilterModel& current) const {
        return options_.current_weights ? current.weights : snapshots_[i].model.weights;
    }

    std::size_t Size() const { return snapshots_.size(); }
    const ViewSnapshot& operator[](std::size_t i) const { return snapshots_[i]; }
    float ReferenceAspect() const { return reference_aspect_; }
    const ViewSnapshotOptions& Options() const { return options_; }

private:
    void Store(ViewSnapshot snapshot);

    ViewSnapshotOptions options_;
    std::vector<ViewSnapshot> snapshots_;
    float reference_aspect_ = 1;  // rho_0
};

}  // namespace rgbdbench::otr
