#include "ViewSnapshots.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace rgbdbench::otr {

ViewSnapshots::ViewSnapshots(ViewSnapshotOptions options) : options_(options) {
    if (!(options_.aspect_threshold >= 0) || options_.evaluation_interval_frames < 1 ||
        options_.max_count < 0 || !(options_.near_copy_ratio >= 0))
        throw std::invalid_argument(
            "ViewSnapshots: aspect_threshold must be >= 0, evaluation_interval_frames >= 1, "
            "max_count >= 0, near_copy_ratio >= 0");
}

void ViewSnapshots::Reset(float initial_aspect) {
    snapshots_.clear();
    reference_aspect_ = initial_aspect;
}

bool ViewSnapshots::Offer(const FilterModel& current, float aspect, bool confident, bool fit_passed,
                          const std::vector<cv::Mat>& view_fft, float typical_peak) {
    if (!confident || !fit_passed || !std::isfinite(aspect) || current.Empty()) return false;
    if (!(std::abs(reference_aspect_ - aspect) > options_.aspect_threshold)) return false;
    if (!view_fft.empty() && IsNearCopy(view_fft, current)) return false;
    Store(ViewSnapshot{current.Clone(), aspect, typical_peak});
    reference_aspect_ = aspect;
    return true;
}

void ViewSnapshots::KeepAtLoss(const FilterModel& current, float aspect, float typical_peak) {
    if (current.Empty()) return;
    Store(ViewSnapshot{current.Clone(), std::isfinite(aspect) ? aspect : 0.0f, typical_peak});
}

bool ViewSnapshots::IsNearCopy(const std::vector<cv::Mat>& view_fft,
                               const FilterModel& current) const {
    if (!(options_.near_copy_ratio > 0) || snapshots_.empty()) return false;
    const float own = FindPeak(WeightedResponse(view_fft, current.spectra, current.weights)).value;
    for (std::size_t i = 0; i < snapshots_.size(); ++i) {
        const float peak =
            FindPeak(WeightedResponse(view_fft, snapshots_[i].model.spectra, WeightsOf(i, current)))
                .value;
        if (peak >= options_.near_copy_ratio * own) return true;
    }
    return false;
}

bool ViewSnapshots::EvaluationDue(int frame) const {
    return !snapshots_.empty() && frame > 0 && frame % options_.evaluation_interval_frames == 0;
}

bool ViewSnapshots::ConvertsUnits(int index, float current_typical) const {
    return index >= 0 && options_.own_reference && current_typical > 0 &&
           snapshots_.at(static_cast<std::size_t>(index)).typical_peak > 0;
}

float ViewSnapshots::InCurrentUnits(int index, float value, float current_typical) const {
    if (!ConvertsUnits(index, current_typical)) return value;
    return value * current_typical / snapshots_[static_cast<std::size_t>(index)].typical_peak;
}

FilterChoice ViewSnapshots::Evaluate(const std::vector<cv::Mat>& features_fft,
                                     const FilterModel& current, float current_typical) const {
    FilterChoice best;
    best.peak = FindPeak(WeightedResponse(features_fft, current.spectra, current.weights));
    for (std::size_t i = 0; i < snapshots_.size(); ++i) {
        const FilterModel& m = snapshots_[i].model;
        Peak p = FindPeak(WeightedResponse(features_fft, m.spectra, WeightsOf(i, current)));
        p.value = InCurrentUnits(static_cast<int>(i), p.value, current_typical);
        if (p.value > best.peak.value) {
            best.index = static_cast<int>(i);
            best.peak = p;
        }
    }
    return best;
}

void ViewSnapshots::Adopt(int index, FilterModel& current, float current_aspect,
                          float current_typical) {
    if (index < 0 || static_cast<std::size_t>(index) >= snapshots_.size())
        throw std::out_of_range("ViewSnapshots::Adopt: no snapshot " + std::to_string(index));
    // Everything that may throw comes before the set or current changes.
    snapshots_.reserve(snapshots_.size() + 1);
    std::vector<float> weights = options_.current_weights ? current.weights : std::vector<float>{};
    const auto at = snapshots_.begin() + index;
    FilterModel winner = options_.adoption_moves ? std::move(at->model) : at->model.Clone();
    if (options_.adoption_moves) snapshots_.erase(at);
    if (options_.current_weights) winner.weights = std::move(weights);
    Store(ViewSnapshot{std::move(current), current_aspect, current_typical});
    current = std::move(winner);
}

void ViewSnapshots::Store(ViewSnapshot snapshot) {
    if (options_.max_count == 0 ||
        snapshots_.size() < static_cast<std::size_t>(options_.max_count)) {
        snapshots_.push_back(std::move(snapshot));
        return;
    }
    std::size_t nearest = 0;
    for (std::size_t i = 1; i < snapshots_.size(); ++i)
        if (std::abs(snapshots_[i].aspect - snapshot.aspect) <
            std::abs(snapshots_[nearest].aspect - snapshot.aspect))
            nearest = i;
    snapshots_[nearest] = std::move(snapshot);
}

}  // namespace rgbdbench::otr
