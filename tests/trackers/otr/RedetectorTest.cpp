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

constexpr int kMap = 32;     // template feature map, cells
constexpr int kBox = 12;     // target box, cells, centred in the template
constexpr int kChannels = 6;

// The features of one target: kChannels random kBox x kBox patterns.
std::vector<cv::Mat> Target(int seed) {
    std::vector<cv::Mat> t;
    for (int d = 0; d < kChannels; ++d)
        t.push_back(RandomMap(cv::Size(kBox, kBox), seed * 1000 + d));
    return t;
}

// A fresh random background of side cells with target pasted centred at (cx, cy).
std::vector<cv::Mat> Scene(int side, const std::vector<cv::Mat>& target, int cx, int cy,
                           int seed) {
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
    m.spectra = LearnConstrainedFilter(spectra, Fft(GaussianLabel(cv::Size(kMap, kMap), 1.0)),
                                       mask);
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

TEST(Redetector, ZeroPaddingToTheMapSizeIsTheIdentityAndOddMarginsAreRefused) {
    const FilterModel f = LearnOn(Target(1), 2);
    const auto same = ZeroPadFilter(f.spectra, cv::Size(kMap, kMap));
    for (size_t d = 0; d < same.size(); ++d)
        EXPECT_LT(cv::norm(same[d], f.spectra[d], cv::NORM_INF),
                  1e-4 * std::max(1.0, cv::norm(f.spectra[d], cv::NORM_INF)));
    EXPECT_THROW(ZeroPadFilter(f.spectra, cv::Size(kMap + 3, kMap + 4)), std::invalid_argument);
    EXPECT_THROW(ZeroPadFilter(f.spectra, cv::Size(kMap - 2, kMap)), std::invalid_argument);
}

TEST(Redetector, FindsTheTargetFarOutsideTheNormalSearchRange) {
    const auto target = Target(1);
    const FilterModel current = LearnOn(target, 2);
    const Redetector r;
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
    const Redetector r;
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
