// View-specific snapshots: the creation rule, the evaluation that picks the filter of the view
// at hand, adoption, and the bound on the set.
#include "core/ViewSnapshots.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "SyntheticImages.h"

namespace rgbdbench::otr {
namespace {

using testing::RandomMap;

const cv::Size kMap(40, 40);

// The feature channels of one "view" of the target: a random pattern per channel.
std::vector<cv::Mat> View(int seed, int channels = 6) {
    std::vector<cv::Mat> c;
    for (int i = 0; i < channels; ++i) c.push_back(RandomMap(kMap, seed * 100 + i));
    return c;
}

// (A new vector of new maps: assigning c.mul(w) to a header would write into the view's own
// pixels, which the caller still holds.)
std::vector<cv::Mat> Windowed(const std::vector<cv::Mat>& channels) {
    const cv::Mat w = HannWindow(kMap);
    std::vector<cv::Mat> out;
    for (const auto& c : channels) out.push_back(c.mul(w));
    return out;
}

// A filter learnt on one view, constrained to the central box like the tracker's.
FilterModel LearnOn(const std::vector<cv::Mat>& view) {
    cv::Mat mask = cv::Mat::zeros(kMap, CV_32F);
    mask(cv::Rect(12, 12, 16, 16)).setTo(1.0f);
    const auto spectra = Fft(Windowed(view));
    FilterModel m;
    m.spectra = LearnConstrainedFilter(spectra, Fft(GaussianLabel(kMap, 1.0)), mask);
    m.weights = ChannelReliability(spectra, m.spectra);
    return m;
}

double MaxAbsDifference(const FilterModel& a, const FilterModel& b) {
    double worst = 0;
    for (size_t d = 0; d < a.spectra.size(); ++d)
        worst = std::max(worst, cv::norm(a.spectra[d], b.spectra[d], cv::NORM_INF));
    return worst;
}

TEST(ViewSnapshots, StoresOnlyWhenConfidentFitPassedAndTheAspectMovedMoreThanTau) {
    ViewSnapshots set;  // tau_rho = 0.2
    set.Reset(1.0f);
    const FilterModel f = LearnOn(View(1));
    EXPECT_FALSE(set.Offer(f, 1.15f, true, true)) << "|delta rho| = 0.15 <= tau";
    EXPECT_FALSE(set.Offer(f, 1.3f, false, true)) << "not a confident frame";
    EXPECT_FALSE(set.Offer(f, 1.3f, true, false)) << "pre-image fit failed";
    EXPECT_EQ(set.Size(), 0u);
    EXPECT_FLOAT_EQ(set.ReferenceAspect(), 1.0f) << "a refused offer leaves rho_0 alone";
    EXPECT_TRUE(set.Offer(f, 1.3f, true, true));
    EXPECT_EQ(set.Size(), 1u);
    EXPECT_FLOAT_EQ(set.ReferenceAspect(), 1.3f);
    EXPECT_FLOAT_EQ(set[0].aspect, 1.3f);
    // rho_0 moved with the snapshot: 1.45 is 0.15 from it, 1.09 is 0.21.
    EXPECT_FALSE(set.Offer(f, 1.45f, true, true));
    EXPECT_TRUE(set.Offer(f, 1.09f, true, true));
    EXPECT_EQ(set.Size(), 2u);
    // Both directions and a non-finite aspect.
    EXPECT_FALSE(set.Offer(f, std::nanf(""), true, true));
    set.Reset(2.0f);
    EXPECT_EQ(set.Size(), 0u);
    EXPECT_TRUE(set.Offer(f, 1.7f, true, true));
}

TEST(ViewSnapshots, AViewAKeptSnapshotAlreadyFindsIsNotStoredAgain) {
    const auto a = View(1), b = View(2);
    ViewSnapshots set;  // near_copy_ratio 0.9
    set.Reset(1.0f);
    ASSERT_TRUE(set.Offer(LearnOn(a), 1.3f, true, true, Fft(Windowed(a))));
    // Back at view a with the aspect moved again: the snapshot of a finds it as well as a
    // filter learnt there, so it is a near copy; view b is new.
    const FilterModel again = LearnOn(a);
    EXPECT_TRUE(set.IsNearCopy(Fft(Windowed(a)), again));
    EXPECT_FALSE(set.Offer(again, 1.0f, true, true, Fft(Windowed(a))));
    EXPECT_FLOAT_EQ(set.ReferenceAspect(), 1.3f) << "a refused offer leaves rho_0 alone";
    const FilterModel other = LearnOn(b);
    EXPECT_FALSE(set.IsNearCopy(Fft(Windowed(b)), other));
    EXPECT_TRUE(set.Offer(other, 1.0f, true, true, Fft(Windowed(b))));
    EXPECT_EQ(set.Size(), 2u);
    // Without features, or with the check off, only the aspect decides.
    ViewSnapshotOptions off;
    off.near_copy_ratio = 0;
    ViewSnapshots unchecked(off);
    unchecked.Reset(1.0f);
    ASSERT_TRUE(unchecked.Offer(LearnOn(a), 1.3f, true, true, Fft(Windowed(a))));
    EXPECT_FALSE(unchecked.IsNearCopy(Fft(Windowed(a)), again));
    EXPECT_TRUE(unchecked.Offer(again, 1.0f, true, true, Fft(Windowed(a))));
}

TEST(ViewSnapshots, ASnapshotIsAFrozenCopyOfTheCurrentFilter) {
    ViewSnapshots set;
    set.Reset(1.0f);
    FilterModel current = LearnOn(View(1));
    ASSERT_TRUE(set.Offer(current, 0.5f, true, true));
    const FilterModel before = set[0].model.Clone();
    Blend(current.spectra, LearnOn(View(2)).spectra, 0.5f);  // in place, as the tracker does
    EXPECT_EQ(MaxAbsDifference(set[0].model, before), 0.0);
    EXPECT_GT(MaxAbsDifference(current, before), 0.0);
}

TEST(ViewSnapshots, TheSnapshotOfViewAWinsOnViewAOverTheCurrentFilterOfViewB) {
    const auto a = View(1), b = View(2), c = View(3);
    ViewSnapshots set;
    set.Reset(1.0f);
    ASSERT_TRUE(set.Offer(LearnOn(a), 0.6f, true, true));
    ASSERT_TRUE(set.Offer(LearnOn(c), 1.4f, true, true));
    const FilterModel current = LearnOn(b);

    FilterChoice on_a = set.Evaluate(Fft(Windowed(a)), current);
    EXPECT_EQ(on_a.index, 0);
    EXPECT_NEAR(on_a.peak.displacement.x, 0, 0.3);
    EXPECT_NEAR(on_a.peak.displacement.y, 0, 0.3);
    EXPECT_EQ(set.Evaluate(Fft(Windowed(c)), current).index, 1);
    EXPECT_EQ(set.Evaluate(Fft(Windowed(b)), current).index, -1) << "the current view keeps it";
}

// snapshot_own_reference: a filter whose responses are higher everywhere (here: 4 times the
// gain) must not win the comparison by its gain alone. On a view that is 30% view a and 70%
// view b, the snapshot of a peaks higher in raw value than the current filter of b, but
// against its own typical peak it explains the view less well than the current filter does.
TEST(ViewSnapshots, WithItsOwnReferenceASnapshotDoesNotWinByItsGainAlone) {
    const auto a = View(1), b = View(2);
    FilterModel loud = LearnOn(a);
    for (cv::Mat& s : loud.spectra) s *= 4.0;
    const FilterModel current = LearnOn(b);
    auto peak = [](const FilterModel& m, const std::vector<cv::Mat>& view) {
        return FindPeak(WeightedResponse(Fft(Windowed(view)), m.spectra, m.weights)).value;
    };
    const float loud_typical = peak(loud, a), current_typical = peak(current, b);
    std::vector<cv::Mat> mixed;
    for (size_t d = 0; d < a.size(); ++d) mixed.push_back(0.3 * a[d] + 0.7 * b[d]);
    const auto mixed_fft = Fft(Windowed(mixed));
    ASSERT_GT(peak(loud, mixed), peak(current, mixed)) << "the case needs a louder snapshot";

    for (const bool own : {false, true}) {
        ViewSnapshotOptions o;
        o.own_reference = own;
        ViewSnapshots set(o);
        set.Reset(1.0f);
        ASSERT_TRUE(set.Offer(loud, 0.5f, true, true, {}, loud_typical));
        EXPECT_FLOAT_EQ(set[0].typical_peak, loud_typical);
        const FilterChoice choice = set.Evaluate(mixed_fft, current, current_typical);
        EXPECT_EQ(choice.index, own ? -1 : 0) << "own_reference " << own;
        EXPECT_FLOAT_EQ(set.InCurrentUnits(0, 2.0f, current_typical),
                        own ? 2.0f * current_typical / loud_typical : 2.0f);
        EXPECT_FLOAT_EQ(set.InCurrentUnits(-1, 2.0f, current_typical), 2.0f);
        EXPECT_FLOAT_EQ(set.InCurrentUnits(0, 2.0f, 0.0f), 2.0f) << "no history: raw";
    }
}

TEST(ViewSnapshots, EvaluationIsDueEveryNthFrameOnceThereIsASnapshot) {
    ViewSnapshotOptions o;
    o.evaluation_interval_frames = 5;
    ViewSnapshots set(o);
    set.Reset(1.0f);
    EXPECT_FALSE(set.EvaluationDue(5)) << "nothing to compare with";
    ASSERT_TRUE(set.Offer(LearnOn(View(1)), 2.0f, true, true));
    for (int frame = 1; frame <= 20; ++frame)
        EXPECT_EQ(set.EvaluationDue(frame), frame % 5 == 0) << frame;
}

TEST(ViewSnapshots, AdoptingASnapshotKeepsTheReplacedFilterInTheSet) {
    ViewSnapshots set;
    set.Reset(1.0f);
    const FilterModel a = LearnOn(View(1)), b = LearnOn(View(2));
    ASSERT_TRUE(set.Offer(a, 0.5f, true, true));
    FilterModel current = b.Clone();
    set.Adopt(0, current, 0.9f);
    EXPECT_EQ(MaxAbsDifference(current, a), 0.0);
    EXPECT_EQ(current.weights, a.weights);
    ASSERT_EQ(set.Size(), 2u);
    EXPECT_EQ(MaxAbsDifference(set[1].model, b), 0.0);
    EXPECT_FLOAT_EQ(set[1].aspect, 0.9f);
    // The adopted filter goes on learning without touching the snapshot it came from.
    Blend(current.spectra, b.spectra, 0.5f);
    EXPECT_EQ(MaxAbsDifference(set[0].model, a), 0.0);
    EXPECT_THROW(set.Adopt(2, current, 1.0f), std::out_of_range);
}

// snapshot_adoption_moves. A snapshot's typical peak is fixed when it is stored; once it is
// adopted, the presence history follows the peaks of the filter learning from it. When those
// are higher than the stored typical one, the frozen copy left in the set explains the view
// "better" in its own units than the filter that learns from it, and wins every evaluation
// (the tracker then shelves the learnt filter each N_R frames). Moved out of the set, it
// cannot.
TEST(ViewSnapshots, AnAdoptedSnapshotThatLeavesTheSetDoesNotWinBackFromItsOwnCopy) {
    const auto a = View(1), b = View(2);
    const FilterModel of_a = LearnOn(a);
    const auto a_fft = Fft(Windowed(a));
    const float peak_on_a = FindPeak(WeightedResponse(a_fft, of_a.spectra, of_a.weights)).value;
    for (const bool moves : {false, true}) {
        ViewSnapshotOptions o;
        o.adoption_moves = moves;
        ViewSnapshots set(o);
        set.Reset(1.0f);
        // Stored while the history's mean was below its peaks on a (a view still being
        // learnt), and then adopted from a filter of view b.
        ASSERT_TRUE(set.Offer(of_a, 0.5f, true, true, {}, 0.6f * peak_on_a));
        FilterModel current = LearnOn(b);
        set.Adopt(0, current, 0.9f, 1.0f);
        ASSERT_EQ(set.Size(), moves ? 1u : 2u) << moves;
        EXPECT_FLOAT_EQ(set[set.Size() - 1].aspect, 0.9f) << "the replaced filter is kept";
        EXPECT_EQ(MaxAbsDifference(current, of_a), 0.0) << moves;
        for (size_t i = 0; moves && i < set.Size(); ++i)
            EXPECT_GT(MaxAbsDifference(set[i].model, of_a), 0.0) << "no copy of a is left";
        // The copy goes on tracking view a; the history comes to its peaks there.
        const FilterChoice next = set.Evaluate(a_fft, current, peak_on_a);
        EXPECT_EQ(next.index, moves ? -1 : 0)
            << (moves ? "the current filter keeps view a" : "the frozen copy wins back");
    }
    // The cause is the stale typical peak: a copy stored with a typical peak above its peak on
    // the view does not win back, kept in the set or not.
    ViewSnapshots set;
    set.Reset(1.0f);
    ASSERT_TRUE(set.Offer(of_a, 0.5f, true, true, {}, 1.2f * peak_on_a));
    FilterModel current = LearnOn(b);
    set.Adopt(0, current, 0.9f, 1.0f);
    EXPECT_EQ(set.Evaluate(a_fft, current, peak_on_a).index, -1);
}

TEST(ViewSnapshots, WithTheCurrentWeightsASnapshotIsOnlyItsFilter) {
    // The authors' rule: every candidate is weighed by the current filter's channel weights,
    // and adopting a snapshot takes its filter but keeps the current weights.
    const FilterModel a = LearnOn(View(1)), b = LearnOn(View(2));
    FilterModel current = b.Clone();
    // Weights that differ from a's: all on the channel a relies on least.
    const auto least = std::min_element(a.weights.begin(), a.weights.end()) - a.weights.begin();
    current.weights.assign(a.weights.size(), 0.0f);
    current.weights[static_cast<size_t>(least)] = 1.0f;
    const auto view_a = Fft(Windowed(View(1)));
    for (const bool use_current : {false, true}) {
        SCOPED_TRACE(use_current ? "current weights" : "own weights");
        ViewSnapshotOptions o;
        o.current_weights = use_current;
        o.own_reference = false;  // raw peaks, to compare with a direct correlation
        ViewSnapshots set(o);
        set.Reset(1.0f);
        ASSERT_TRUE(set.Offer(a, 0.5f, true, true));
        const std::vector<float>& w = use_current ? current.weights : a.weights;
        EXPECT_EQ(set.WeightsOf(0, current), w);
        const float expected = FindPeak(WeightedResponse(view_a, a.spectra, w)).value;
        const FilterChoice c = set.Evaluate(view_a, current);
        ASSERT_EQ(c.index, 0);
        EXPECT_FLOAT_EQ(c.peak.value, expected);
        FilterModel adopted = current.Clone();
        set.Adopt(0, adopted, 0.9f);
        EXPECT_EQ(MaxAbsDifference(adopted, a), 0.0);
        EXPECT_EQ(adopted.weights, w);
    }
}

TEST(ViewSnapshots, AFullSetReplacesTheSnapshotOfTheNearestAspect) {
    ViewSnapshotOptions o;
    o.max_count = 2;
    ViewSnapshots set(o);
    set.Reset(1.0f);
    const FilterModel f = LearnOn(View(1));
    ASSERT_TRUE(set.Offer(f, 1.3f, true, true));
    ASSERT_TRUE(set.Offer(f, 1.6f, true, true));
    ASSERT_TRUE(set.Offer(f, 0.9f, true, true));
    ASSERT_EQ(set.Size(), 2u);
    EXPECT_FLOAT_EQ(set[0].aspect, 0.9f) << "replaced 1.3, the nearest";
    EXPECT_FLOAT_EQ(set[1].aspect, 1.6f);
}

TEST(ViewSnapshots, AtTheLossTheCurrentFilterIsKeptWhateverItsAspect) {
    // The authors' snapshot at the loss: no aspect rule, rho_0 unchanged, the bound still holds.
    ViewSnapshotOptions o;
    o.max_count = 2;
    ViewSnapshots set(o);
    set.Reset(1.0f);
    const FilterModel f = LearnOn(View(3)), g = LearnOn(View(4));
    ASSERT_FALSE(set.Offer(f, 1.05f, true, true)) << "within tau of rho_0";
    set.KeepAtLoss(f, 1.05f, 0.7f);
    ASSERT_EQ(set.Size(), 1u);
    EXPECT_EQ(MaxAbsDifference(set[0].model, f), 0.0);
    EXPECT_FLOAT_EQ(set[0].aspect, 1.05f);
    EXPECT_FLOAT_EQ(set[0].typical_peak, 0.7f);
    EXPECT_FLOAT_EQ(set.ReferenceAspect(), 1.0f);
    set.KeepAtLoss(g, 1.5f);
    set.KeepAtLoss(f, 1.4f);
    ASSERT_EQ(set.Size(), 2u);
    EXPECT_FLOAT_EQ(set[1].aspect, 1.4f) << "replaced 1.5, the nearest";
    set.KeepAtLoss(FilterModel{}, 1.0f);
    EXPECT_EQ(set.Size(), 2u) << "an empty filter is not kept";
}

TEST(ViewSnapshots, RejectsMeaninglessOptions) {
    ViewSnapshotOptions o;
    o.evaluation_interval_frames = 0;
    EXPECT_THROW(ViewSnapshots{o}, std::invalid_argument);
    o = {};
    o.aspect_threshold = -1;
    EXPECT_THROW(ViewSnapshots{o}, std::invalid_argument);
    o = {};
    o.max_count = -1;
    EXPECT_THROW(ViewSnapshots{o}, std::invalid_argument);
    o = {};
    o.near_copy_ratio = -0.5f;
    EXPECT_THROW(ViewSnapshots{o}, std::invalid_argument);
}

}  // namespace
}  // namespace rgbdbench::otr
