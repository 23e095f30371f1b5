// Re-detection: the growing region, zero-padded filters finding a target far outside the
// normal search range, the choice among snapshots, and the depth-ratio scale.
#include "core/Redetector.h"

#include <gtest/gtest.h>

#include <cmath>

#include "SyntheticImages.h"

namespace rgbdbench::otr {
namespace {

using testing::RandomMap;
using testing::RenderSquare;

constexpr int kMap = 32;  // template feature map, cells
constexpr int kBox = 12;  // target box, cells, centred in the template
constexpr int kChannels = 6;

// The features of one target: kChannels random kBox x kBox patterns.
std::vector<cv::Mat> Target(int seed) {
    std::vector<cv::Mat> t;
    for (int d = 0; d < kChannels; ++d)
        t.push_back(RandomMap(cv::Size(kBox, kBox), seed * 1000 + d));
    return t;
}

// A fresh random background of side cells with target pasted centred at (cx, cy).
std::vector<cv::Mat> Scene(int side, const std::vector<cv::Mat>& target, int cx, int cy, int seed) {
    std::vector<cv::Mat> s;
    for (int d = 0; d < kChannels; ++d) {
        cv::Mat m = RandomMap(cv::Size(side, side), seed * 1000 + d);
        target[d].copyTo(m(cv::Rect(cx - kBox / 2, cy - kBox / 2, kBox, kBox)));
        s.push_back(m);
    }
    return s;
}

// The filter a tracker would learn on the target centred in its template.
FilterModel LearnOn(const std::vector<cv::Mat>& target, int seed) {
    std::vector<cv::Mat> patch = Scene(kMap, target, kMap / 2, kMap / 2, seed);
    const cv::Mat window = HannWindow(cv::Size(kMap, kMap));
    for (auto& c : patch) c = c.mul(window);
    cv::Mat mask = cv::Mat::zeros(kMap, kMap, CV_32F);
    mask(cv::Rect(kMap / 2 - kBox / 2, kMap / 2 - kBox / 2, kBox, kBox)).setTo(1.0f);
    const auto spectra = Fft(patch);
    FilterModel m;
    m.spectra =
        LearnConstrainedFilter(spectra, Fft(GaussianLabel(cv::Size(kMap, kMap), 1.0)), mask);
    m.weights = ChannelReliability(spectra, m.spectra);
    return m;
}

TEST(Redetector, TheRegionGrowsByAlphaPerLostFrameUpToTheCap) {
    Redetector r(RedetectionOptions{1.07f, 2.0f});
    EXPECT_FLOAT_EQ(r.SearchFactor(0), 1.0f);
    EXPECT_NEAR(r.SearchFactor(5), std::pow(1.07, 5), 1e-5);
    EXPECT_FLOAT_EQ(r.SearchFactor(11), 2.0f) << "1.07^11 = 2.10 is capped";
    EXPECT_FLOAT_EQ(r.SearchFactor(1000), 2.0f);
    for (float f : {1.0f, 1.07f, 1.3f, 1.5f, 2.0f, 2.77f}) {
        const int side = Redetector::RegionMapSide(kMap, f);
        EXPECT_GE(side, kMap);
        EXPECT_EQ((side - kMap) % 2, 0) << f;
        EXPECT_LE(std::abs(side - kMap * f), 1.5f) << f;
    }
    EXPECT_THROW(Redetector(RedetectionOptions{0.9f, 2.0f}), std::invalid_argument);
}

TEST(Redetector, TheRegionInTheImageIsClippedAndRoundedToEvenMargins) {
    const cv::Size image(640, 480);
    const float side = 200.0f;  // px, 40 cells: 5 px per cell
    // Near the right border: the square [450, 750] x [140, 440] is clipped to x <= 640: 190 px
    // = 38 cells, rounded up to the template's 40, and moved inside the image.
    SearchRegion r = Redetector::RegionInImage({600, 290}, side, 40, 1.5f, image);
    EXPECT_EQ(r.map, cv::Size(40, 60));
    EXPECT_NEAR(r.size_px.width, 200, 1e-3);
    EXPECT_NEAR(r.size_px.height, 300, 1e-3);
    EXPECT_NEAR(r.centre_px.x, 540, 1e-3) << "its right edge on the image's";
    EXPECT_NEAR(r.centre_px.y, 290, 1e-3);
    // Grown further, wider than the template: 2.5 * 200 = 500 px around x = 600 -> [350, 640].
    r = Redetector::RegionInImage({600, 290}, side, 40, 2.5f, image);
    EXPECT_EQ((r.map.width - 40) % 2, 0);
    EXPECT_EQ((r.map.height - 40) % 2, 0);
    EXPECT_EQ(r.map.width, 58) << "290 px = 58 cells";
    EXPECT_NEAR(r.centre_px.x + r.size_px.width / 2, 640, 1e-3);
    // Grown without bound: the whole image, and no more than a cell or two around it.
    r = Redetector::RegionInImage({600, 100}, side, 40, 1e9f, image);
    EXPECT_NEAR(r.centre_px.x, 320, 5.0f);
    EXPECT_NEAR(r.centre_px.y, 240, 5.0f);
    EXPECT_GE(r.size_px.width, 640);
    EXPECT_LE(r.size_px.width, 640 + 2 * 5.0f);
    EXPECT_GE(r.size_px.height, 480);
    EXPECT_LE(r.size_px.height, 480 + 2 * 5.0f);
    // An image smaller than the template: the template map, never less.
    r = Redetector::RegionInImage({50, 40}, side, 40, 3.0f, cv::Size(100, 80));
    EXPECT_EQ(r.map, cv::Size(40, 40));
}

TEST(Redetector, ZeroPaddingToTheMapSizeIsTheIdentityAndOddMarginsAreRefused) {
    const FilterModel f = LearnOn(Target(1), 2);
    const auto same = ZeroPadFilter(f.spectra, cv::Size(kMap, kMap));
    for (size_t d = 0; d < same.size(); ++d)
        EXPECT_LT(cv::norm(same[d], f.spectra[d], cv::NORM_INF),
                  1e-4 * std::max(1.0, cv::norm(f.spectra[d], cv::NORM_INF)));
    EXPECT_THROW(ZeroPadFilter(f.spectra, cv::Size(kMap + 3, kMap + 4)), std::invalid_argument);
    EXPECT_THROW(ZeroPadFilter(f.spectra, cv::Size(kMap - 2, kMap)), std::invalid_argument);
}

// Our region search: each filter's own channel weights, the current filter always tried (the
// defaults are the authors': uniform weights, only the snapshots once there are any).
RedetectionOptions Ours() {
    RedetectionOptions o;
    o.uniform_channel_weights = false;
    o.snapshots_only = false;
    return o;
}

TEST(Redetector, FindsTheTargetFarOutsideTheNormalSearchRange) {
    const auto target = Target(1);
    const FilterModel current = LearnOn(target, 2);
    Redetector r;
    const int side = Redetector::RegionMapSide(kMap, 2.6f);
    // The normal search reaches +-kMap/2 = 16 cells; these offsets are beyond it.
    for (const cv::Point offset : {cv::Point(25, -20), cv::Point(-27, 3), cv::Point(0, 28)}) {
        const auto region =
            Scene(side, target, side / 2 + offset.x, side / 2 + offset.y, 7 + offset.x);
        const FilterChoice c = r.Search(Fft(region), current, nullptr);
        EXPECT_EQ(c.index, -1);
        EXPECT_NEAR(c.peak.displacement.x, offset.x, 1.0) << offset;
        EXPECT_NEAR(c.peak.displacement.y, offset.y, 1.0) << offset;
    }
}

TEST(Redetector, PicksTheSnapshotOfTheTargetInTheRegion) {
    const auto a = Target(1), b = Target(2), c = Target(3);
    const FilterModel current = LearnOn(a, 11);
    ViewSnapshots snapshots;
    snapshots.Reset(1.0f);
    ASSERT_TRUE(snapshots.Offer(LearnOn(b, 12), 1.5f, true, true));
    ASSERT_TRUE(snapshots.Offer(LearnOn(c, 13), 0.5f, true, true));
    Redetector r(Ours());
    const int side = Redetector::RegionMapSide(kMap, 2.0f);
    struct Case {
        const std::vector<cv::Mat>* target;
        int expected;
        cv::Point offset;
    };
    for (const Case& k : {Case{&c, 1, {-20, 18}}, Case{&b, 0, {22, 5}}, Case{&a, -1, {-4, -21}}}) {
        const auto region =
            Scene(side, *k.target, side / 2 + k.offset.x, side / 2 + k.offset.y, 20 + k.expected);
        const FilterChoice choice = r.Search(Fft(region), current, &snapshots);
        EXPECT_EQ(choice.index, k.expected);
        EXPECT_NEAR(choice.peak.displacement.x, k.offset.x, 1.0) << k.expected;
        EXPECT_NEAR(choice.peak.displacement.y, k.offset.y, 1.0) << k.expected;
    }
}

TEST(Redetector, UniformWeightsSumTheChannelResponsesEqually) {
    // The authors' region search: every channel weighs 1/C, whatever the filter's reliability
    // weights say. With all the weight on one channel the learnt sum is that channel's
    // response; uniform, it is the channels' mean.
    const auto target = Target(4);
    FilterModel current = LearnOn(target, 5);
    current.weights.assign(kChannels, 0.0f);
    current.weights[2] = 1.0f;
    const int side = Redetector::RegionMapSide(kMap, 2.0f);
    const auto region = Fft(Scene(side, target, side / 2 + 9, side / 2 - 7, 31));
    const std::vector<cv::Mat> padded = ZeroPadFilter(current.spectra, cv::Size(side, side));
    RedetectionOptions uniform_options = Ours();
    uniform_options.uniform_channel_weights = true;
    Redetector learnt(Ours()), uniform(uniform_options);
    const Peak one = learnt.Search(region, current, nullptr).peak;
    const Peak mean = uniform.Search(region, current, nullptr).peak;
    const std::vector<float> equal(kChannels, 1.0f / kChannels);
    EXPECT_FLOAT_EQ(one.value, FindPeak(WeightedResponse(region, padded, current.weights)).value);
    EXPECT_FLOAT_EQ(mean.value, FindPeak(WeightedResponse(region, padded, equal)).value);
    EXPECT_GT(std::abs(one.value - mean.value), 1e-3f * std::abs(one.value));
    EXPECT_NEAR(mean.displacement.x, 9, 1.0);
    EXPECT_NEAR(mean.displacement.y, -7, 1.0);
}

TEST(Redetector, SnapshotsOnlySkipsTheCurrentFilterOnceThereIsASnapshot) {
    // The current filter's own target is in the region; the authors' search, given a snapshot,
    // answers with the snapshot anyway, and without one with the current filter.
    const auto a = Target(1), b = Target(2);
    const FilterModel current = LearnOn(a, 11);
    ViewSnapshots snapshots;
    snapshots.Reset(1.0f);
    RedetectionOptions options = Ours();
    options.snapshots_only = true;
    Redetector theirs(options), ours(Ours());
    const int side = Redetector::RegionMapSide(kMap, 2.0f);
    const auto region = Fft(Scene(side, a, side / 2 - 10, side / 2 + 12, 41));
    ViewSnapshots none;
    none.Reset(1.0f);
    EXPECT_EQ(theirs.Search(region, current, &none).index, -1);
    ASSERT_TRUE(snapshots.Offer(LearnOn(b, 12), 1.5f, true, true));
    const FilterChoice with_current = ours.Search(region, current, &snapshots);
    const FilterChoice snapshot = theirs.Search(region, current, &snapshots);
    EXPECT_EQ(with_current.index, -1);
    EXPECT_NEAR(with_current.peak.displacement.x, -10, 1.0);
    EXPECT_EQ(snapshot.index, 0);
    EXPECT_LT(snapshot.peak.value, with_current.peak.value);
}

TEST(Redetector, WithAdoptionsMovedOutTheCurrentFilterIsAlwaysTried) {
    // snapshot_adoption_moves: the view of a filter adopted from a snapshot is in no snapshot
    // any more, so the authors' search (snapshots only) tries the current filter too.
    const auto a = Target(1), b = Target(2);
    const FilterModel current = LearnOn(a, 11);
    ViewSnapshotOptions moves;
    moves.adoption_moves = true;
    ViewSnapshots snapshots(moves);
    snapshots.Reset(1.0f);
    ASSERT_TRUE(snapshots.Offer(LearnOn(b, 12), 1.5f, true, true));
    RedetectionOptions options = Ours();
    options.snapshots_only = true;
    Redetector theirs(options);
    const int side = Redetector::RegionMapSide(kMap, 2.0f);
    const auto region = Fft(Scene(side, a, side / 2 - 10, side / 2 + 12, 41));
    const FilterChoice found = theirs.Search(region, current, &snapshots);
    EXPECT_EQ(found.index, -1);
    EXPECT_NEAR(found.peak.displacement.x, -10, 1.0);
    EXPECT_NEAR(found.peak.displacement.y, 12, 1.0);
}

TEST(Redetector, KeptPaddingIsForgottenOnRequestAndOnANewRegionSize) {
    const auto a = Target(1), b = Target(2);
    Redetector r;
    const int side = Redetector::RegionMapSide(kMap, 2.0f);
    const auto region = Fft(Scene(side, b, side / 2 + 20, side / 2 - 15, 31));
    const FilterModel filter_a = LearnOn(a, 11), filter_b = LearnOn(b, 12);
    const FilterChoice with_a = r.Search(region, filter_a, nullptr);
    // Same region size, another filter: without Forget() the kept padding of a answers (with
    // b's channel weights, which are not kept).
    const FilterChoice stale = r.Search(region, filter_b, nullptr);
    Redetector other;
    const FilterChoice expected =
        other.Search(region, FilterModel{filter_a.spectra, filter_b.weights}, nullptr);
    EXPECT_EQ(stale.peak.value, expected.peak.value);
    r.Forget();
    const FilterChoice fresh = r.Search(region, filter_b, nullptr);
    EXPECT_GT(fresh.peak.value, with_a.peak.value);
    EXPECT_NEAR(fresh.peak.displacement.x, 20, 1.0);
    EXPECT_NEAR(fresh.peak.displacement.y, -15, 1.0);
    // Another size pads again by itself.
    const int larger = Redetector::RegionMapSide(kMap, 2.5f);
    const FilterChoice resized =
        r.Search(Fft(Scene(larger, b, larger / 2 - 25, larger / 2 + 10, 32)), filter_b, nullptr);
    EXPECT_NEAR(resized.peak.displacement.x, -25, 1.0);
    EXPECT_NEAR(resized.peak.displacement.y, 10, 1.0);
}

TEST(Redetector, TheDepthRatioRecoversTheScaleOfATargetThatMovedAway) {
    const cv::Size size(320, 240);
    // Pinhole: side * depth is constant. 48 px at 1200 mm, then 36 px at 1600 mm: scale 0.75.
    const auto first = RenderSquare(size, 100, 80, 48, true, 1200);
    const auto later = RenderSquare(size, 200, 120, 36, true, 1600);
    const auto d0 = MedianDepthMm(first.depth, cv::Rect2f(100, 80, 48, 48), 100);
    // Measured with the box of the old size around the new centre: the target fills most of it.
    const auto dt = MedianDepthMm(later.depth, cv::Rect2f(218 - 24, 138 - 24, 48, 48), 100);
    ASSERT_TRUE(d0 && dt);
    EXPECT_FLOAT_EQ(*d0, 1200);
    EXPECT_FLOAT_EQ(*dt, 1600);
    const auto s = DepthRatioScale(d0, dt);
    ASSERT_TRUE(s);
    EXPECT_NEAR(*s, 0.75, 1e-6);
}

TEST(Redetector, MissingDepthGivesNoScale) {
    cv::Mat depth(60, 80, CV_16UC1, cv::Scalar(0));
    depth(cv::Rect(0, 0, 10, 10)).setTo(50);  // below min: missing
    EXPECT_FALSE(MedianDepthMm(depth, cv::Rect2f(-20, -20, 200, 200), 100));
    EXPECT_FALSE(MedianDepthMm(cv::Mat(), cv::Rect2f(0, 0, 10, 10), 100));
    depth(cv::Rect(70, 50, 10, 10)).setTo(900);
    const auto partly_outside = MedianDepthMm(depth, cv::Rect2f(65, 45, 40, 40), 100);
    ASSERT_TRUE(partly_outside);
    EXPECT_FLOAT_EQ(*partly_outside, 900) << "zeros and off-image pixels are not measurements";
    EXPECT_FALSE(DepthRatioScale(std::nullopt, 1000.0f));
    EXPECT_FALSE(DepthRatioScale(1000.0f, std::nullopt));
}

}  // namespace
}  // namespace rgbdbench::otr
