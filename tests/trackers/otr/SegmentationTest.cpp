// Colour + depth segmentation: the MRF separates two regions; missing depth is never target.
#include "core/Segmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <tuple>

namespace rgbdbench::otr {
namespace {

// A 100x100 patch: background colour everywhere, a differently coloured target region, both
// with noise.
struct TwoRegions {
    cv::Mat rgb, depth, truth;  // truth: CV_8U 1 on the target
    cv::Rect2f box;
};

TwoRegions MakeTwoRegions(bool with_depth, int seed) {
    TwoRegions t;
    cv::RNG rng(seed);
    t.rgb.create(100, 100, CV_8UC3);
    t.truth = cv::Mat::zeros(100, 100, CV_8U);
    // The target: an ellipse inside the box, so the box corners are background.
    cv::ellipse(t.truth, cv::Point(50, 50), cv::Size(17, 21), 0, 0, 360, cv::Scalar(1), -1);
    t.box = cv::Rect2f(32, 28, 36, 44);
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) {
            const bool target = t.truth.at<uchar>(y, x) != 0;
            const cv::Vec3b base = target ? cv::Vec3b(200, 60, 40) : cv::Vec3b(50, 90, 200);
            cv::Vec3b p;
            for (int c = 0; c < 3; ++c)
                p[c] = cv::saturate_cast<uchar>(base[c] + rng.gaussian(12.0));
            t.rgb.at<cv::Vec3b>(y, x) = p;
        }
    if (with_depth) {
        t.depth = cv::Mat(100, 100, CV_16UC1, cv::Scalar(3000));
        t.depth.setTo(cv::Scalar(1200), t.truth);
    }
    return t;
}

double Fraction(const cv::Mat& mask, const cv::Mat& where) {
    return static_cast<double>(cv::countNonZero(mask & where)) /
           std::max(1, cv::countNonZero(where));
}

TEST(Segmentation, MrfSeparatesATwoRegionImage) {
    const TwoRegions t = MakeTwoRegions(false, 1);
    ColorDepthSegmenter s;
    s.Init(t.rgb, t.depth, t.box);
    const TwoRegions next = MakeTwoRegions(false, 2);  // new noise, same layout
    const SegmentationResult r = s.Segment(next.rgb, next.depth, next.box);
    const cv::Mat target = next.truth != 0, background = next.truth == 0;
    EXPECT_GT(Fraction(r.mask != 0, target), 0.9);
    EXPECT_LT(Fraction(r.mask != 0, background), 0.05);
    EXPECT_GT(r.box_area_ratio, 0.4f);
    EXPECT_LT(r.box_area_ratio, 0.8f);
}

TEST(Segmentation, LocationPriorIsClippedAndPeaksInTheBox) {
    ColorDepthSegmenter s;
    const cv::Mat p = s.LocationPrior(cv::Size(60, 60), cv::Rect2f(20, 20, 20, 20));
    double lo = 0, hi = 0;
    cv::minMaxLoc(p, &lo, &hi);
    EXPECT_FLOAT_EQ(static_cast<float>(lo), 0.5f);
    EXPECT_FLOAT_EQ(static_cast<float>(hi), 0.9f);
    EXPECT_FLOAT_EQ(p.at<float>(30, 30), 0.9f);
    EXPECT_FLOAT_EQ(p.at<float>(2, 2), 0.5f);
}

TEST(Segmentation, DepthPriorExcludesMissingDepth) {
    TwoRegions t = MakeTwoRegions(true, 3);
    ColorDepthSegmenter s;
    s.Init(t.rgb, t.depth, t.box);
    // A hole of missing depth in the middle of the target.
    cv::Mat depth = t.depth.clone();
    const cv::Rect hole(44, 44, 12, 12);
    depth(hole).setTo(0);
    const cv::Mat prior = s.DepthPrior(depth);
    double hole_max = 0;
    cv::minMaxLoc(prior(hole), nullptr, &hole_max);
    EXPECT_EQ(hole_max, 0.0);
    EXPECT_GT(prior.at<float>(35, 50), 0.5f);  // target depth, outside the hole
    EXPECT_LT(prior.at<float>(5, 5), 0.5f);    // background depth
    const SegmentationResult r = s.Segment(t.rgb, depth, t.box);
    EXPECT_EQ(cv::countNonZero(r.mask(hole)), 0);
    EXPECT_GT(Fraction(r.mask != 0, (t.truth != 0) & (depth > 0)), 0.85);
}

TEST(Segmentation, DepthSeparatesRegionsOfTheSameColour) {
    // Same colour everywhere: only depth can tell the target from the background.
    TwoRegions t = MakeTwoRegions(true, 4);
    cv::RNG rng(9);
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x)
            for (int c = 0; c < 3; ++c)
                t.rgb.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(120 + rng.gaussian(12.0));
    ColorDepthSegmenter s;
    s.Init(t.rgb, t.depth, t.box);
    const SegmentationResult r = s.Segment(t.rgb, t.depth, t.box);
    EXPECT_GT(Fraction(r.mask != 0, t.truth != 0), 0.85);
    EXPECT_LT(Fraction(r.mask != 0, t.truth == 0), 0.05);
}

// Two exact colours and no noise, so that every histogram value is known: red (A) fills the
// box's left half, blue (B) its right half (equal Epanechnikov weight: the halves mirror each
// other); outside the box a band of 21 full rows at the top is red (2100 pixels) and the rest
// blue (6300): the background histogram is 1/4 red, 3/4 blue.
struct TwoColors {
    cv::Mat rgb, left_half;  // left_half: CV_8U, 1 on the box's red half
    cv::Rect2f box{20, 40, 40, 40};
};

TwoColors MakeTwoColors() {
    TwoColors t;
    t.rgb = cv::Mat(100, 100, CV_8UC3, cv::Scalar(0, 0, 255));
    t.rgb(cv::Rect(0, 0, 100, 21)).setTo(cv::Scalar(255, 0, 0));
    t.rgb(cv::Rect(20, 40, 20, 40)).setTo(cv::Scalar(255, 0, 0));
    t.left_half = cv::Mat::zeros(100, 100, CV_8U);
    t.left_half(cv::Rect(20, 40, 20, 40)).setTo(1);
    return t;
}

SegmentationOptions Exact() {
    SegmentationOptions o;
    o.histogram_regulariser = 0.0f;
    return o;
}

// Posterior of a pixel of each colour, with equal location priors.
std::pair<float, float> RedAndBluePosterior(const ColorDepthSegmenter& s, const TwoColors& t) {
    const cv::Mat half(t.rgb.size(), CV_32F, cv::Scalar(0.5));
    const cv::Mat p = s.ColorPosterior(t.rgb, half, half);
    return {p.at<float>(60, 25), p.at<float>(60, 50)};
}

TEST(Segmentation, ClassPriorsWeighTheColorPosterior) {
    const TwoColors t = MakeTwoColors();
    // h_o(red) = h_o(blue) = 1/2, h_b(red) = 1/4, h_b(blue) = 3/4.
    SegmentationOptions no_priors = Exact();
    no_priors.class_prior_object = no_priors.class_prior_background = 1.0f;
    ColorDepthSegmenter equal(no_priors);
    equal.Init(t.rgb, cv::Mat(), t.box);
    auto [red, blue] = RedAndBluePosterior(equal, t);
    EXPECT_NEAR(red, 0.5 / (0.5 + 0.25), 1e-5);
    EXPECT_NEAR(blue, 0.5 / (0.5 + 0.75), 1e-5);
    SegmentationOptions authors = Exact();
    authors.class_prior_background = 5.0f / 3.0f;
    authors.class_prior_object = 1.0f / (1.0f + authors.class_prior_background);
    ColorDepthSegmenter weighted(authors);
    weighted.Init(t.rgb, cv::Mat(), t.box);
    std::tie(red, blue) = RedAndBluePosterior(weighted, t);
    EXPECT_NEAR(red, 0.375 * 0.5 / (0.375 * 0.5 + 5.0 / 3.0 * 0.25), 1e-5);   // 0.310
    EXPECT_NEAR(blue, 0.375 * 0.5 / (0.375 * 0.5 + 5.0 / 3.0 * 0.75), 1e-5);  // 0.130
}

TEST(Segmentation, TheBackgroundRingLeavesFarPixelsOut) {
    const TwoColors t = MakeTwoColors();
    ColorDepthSegmenter whole(Exact());
    whole.Init(t.rgb, cv::Mat(), t.box);
    SegmentationOptions o = Exact();
    o.background_ring_box_sizes = 0.5f;  // x 0..80, y 20..100 around the box
    ColorDepthSegmenter ring(o);
    ring.Init(t.rgb, cv::Mat(), t.box);
    // The histograms hold two non-zero bins: red's is the smaller one in the background.
    auto smaller = [](const std::vector<float>& h) {
        std::vector<float> nz;
        for (float v : h)
            if (v > 0) nz.push_back(v);
        return nz.size() == 2 ? std::min(nz[0], nz[1]) : -1.0f;
    };
    EXPECT_NEAR(smaller(whole.ColorBackground()), 0.25, 1e-6);
    // In the ring only row 20 is red: 80 of its 80 x 80 - 40 x 40 = 4800 pixels.
    EXPECT_NEAR(smaller(ring.ColorBackground()), 80.0 / 4800.0, 1e-6);
    EXPECT_EQ(whole.ColorForeground(), ring.ColorForeground());
}

TEST(Segmentation, TheKernelRadiusWidensTheLocationPrior) {
    SegmentationOptions o;
    o.location_prior_min = 0.0f;
    o.location_prior_max = 1.0f;
    const cv::Rect2f box(20, 20, 40, 40);  // centre (40, 40), half-size 20
    for (const float radius : {1.0f, 1.4142f}) {
        SCOPED_TRACE(radius);
        o.kernel_radius_half_sizes = radius;
        const ColorDepthSegmenter s(o);
        const cv::Mat p = s.LocationPrior(cv::Size(80, 80), box);
        // Epanechnikov: 1 - r^2, r the distance of the pixel's centre in radius x 20 px.
        auto expected = [&](int x, int y) {
            const double dx = (x + 0.5 - 40) / (radius * 20), dy = (y + 0.5 - 40) / (radius * 20);
            return std::max(0.0, 1.0 - dx * dx - dy * dy);
        };
        for (const cv::Point q :
             {cv::Point(49, 39), cv::Point(59, 39), cv::Point(20, 20), cv::Point(5, 70)})
            EXPECT_NEAR(p.at<float>(q), expected(q.x, q.y), 1e-5) << q;
    }
    // The middle of the box's side is the kernel's edge at radius 1, half-way up at sqrt 2.
    o.kernel_radius_half_sizes = 1.0f;
    EXPECT_LT(ColorDepthSegmenter(o).LocationPrior(cv::Size(80, 80), box).at<float>(39, 59), 0.05f);
    o.kernel_radius_half_sizes = 1.4142f;
    EXPECT_NEAR(ColorDepthSegmenter(o).LocationPrior(cv::Size(80, 80), box).at<float>(39, 59),
                0.52f, 0.01f);
}

TEST(Segmentation, ForegroundHistogramsFromTheMask) {
    const TwoColors t = MakeTwoColors();
    cv::Mat depth(100, 100, CV_16UC1, cv::Scalar(3000));
    depth(cv::Rect(20, 40, 20, 40)).setTo(1250);  // red half: bin 12
    depth(cv::Rect(40, 40, 20, 40)).setTo(1550);  // blue half: bin 15, inside the depth window
    for (const bool from_mask : {false, true}) {
        SCOPED_TRACE(from_mask);
        SegmentationOptions o = Exact();
        o.foreground_from_mask = from_mask;
        ColorDepthSegmenter s(o);
        s.Init(t.rgb, depth, t.box);
        const std::vector<float> before = s.ColorForeground(), depth_before = s.DepthForeground();
        s.Update(t.rgb, depth, t.box, t.left_half);  // the mask: the red, near half
        const std::vector<float> after = s.ColorForeground();
        const size_t red = std::max_element(after.begin(), after.end()) - after.begin();
        const float lr = o.color_learning_rate, depth_lr = o.depth_fg_learning_rate;
        if (!from_mask) {
            EXPECT_EQ(after, before);  // the box again: half red, half blue
            EXPECT_NEAR(after[red], 0.5, 1e-6);
            EXPECT_GT(s.DepthForeground()[15], (1 - depth_lr) * depth_before[15] + 0.01f);
        } else {
            // The mask's sample is all red and all near: red moves towards 1 by the learning
            // rate, the far half's depth bin only decays.
            EXPECT_NEAR(after[red], (1 - lr) * before[red] + lr, 1e-5);
            EXPECT_NEAR(s.DepthForeground()[15], (1 - depth_lr) * depth_before[15], 1e-6);
        }
    }
}

TEST(Segmentation, RestartingDepthKeepsTheColourModelAndRebuildsTheDepthOne) {
    // The authors' re-acquisition: the colour histograms stay as learnt, the depth ones are
    // exactly a fresh Init's on the new patch (the target now at another depth).
    const TwoRegions first = MakeTwoRegions(true, 3);
    TwoRegions later = MakeTwoRegions(true, 4);
    later.depth.setTo(cv::Scalar(2100), later.truth);
    ColorDepthSegmenter s, fresh;
    s.Init(first.rgb, first.depth, first.box);
    s.Update(later.rgb, later.depth, later.box);
    const std::vector<float> colour_fg = s.ColorForeground(), colour_bg = s.ColorBackground();
    s.RestartDepth(later.rgb, later.depth, later.box);
    fresh.Init(later.rgb, later.depth, later.box);
    EXPECT_EQ(s.ColorForeground(), colour_fg);
    EXPECT_EQ(s.ColorBackground(), colour_bg);
    EXPECT_EQ(s.DepthForeground(), fresh.DepthForeground());
    EXPECT_EQ(s.DepthBackground(), fresh.DepthBackground());
    // The depth model is the later one: its foreground peak is at 2100 mm, bin 21.
    const std::vector<float>& d = s.DepthForeground();
    EXPECT_EQ(std::max_element(d.begin(), d.end()) - d.begin(), 21);
}

TEST(Segmentation, AuthorsDepthRegularisersAreATriangleAndAnEvenFloor) {
    const TwoColors t = MakeTwoColors();
    cv::Mat depth(100, 100, CV_16UC1, cv::Scalar(3050));  // background: bin 30
    depth(cv::Rect(20, 40, 40, 40)).setTo(1250);          // the whole box: bin 12
    SegmentationOptions o = Exact();
    o.depth_fg_peak_regulariser = 0.02f;
    o.depth_bg_total_regulariser = 0.2f;
    ColorDepthSegmenter s(o);
    s.Init(t.rgb, depth, t.box);
    const int n = o.depth_bins;
    double triangle = 0;
    for (int i = 0; i < n; ++i)
        triangle += 0.02 * (1.0 - std::abs(i - 12) / static_cast<double>(n));
    const auto& fg = s.DepthForeground();
    EXPECT_NEAR(fg[12], (1 + 0.02) / (1 + triangle), 1e-6);
    EXPECT_NEAR(fg[50], 0.02 * (1 - 38.0 / n) / (1 + triangle), 1e-7);
    const auto& bg = s.DepthBackground();
    EXPECT_NEAR(bg[30], (1 + 0.2 / n) / 1.2, 1e-6);
    EXPECT_NEAR(bg[12], 0.2 / n / 1.2, 1e-7);
}

// depth_fg_follows_motion: a target nearing the camera by 1.5 bins (150 mm) a frame, learnt
// from every frame. Followed, the foreground histogram peaks where the next frame's depth will
// be; otherwise it lags behind where it was learnt. A still target is the same either way.
int DepthPeakBin(const ColorDepthSegmenter& s) {
    const std::vector<float>& h = s.DepthForeground();
    return static_cast<int>(std::max_element(h.begin(), h.end()) - h.begin());
}

int PeakLagBins(bool follow, int mm_per_frame, std::vector<float>* histogram = nullptr) {
    SegmentationOptions o;
    o.depth_fg_follows_motion = follow;
    ColorDepthSegmenter s(o);
    TwoRegions t = MakeTwoRegions(true, 5);
    const auto depth_at = [&](int k) {
        cv::Mat d(100, 100, CV_16UC1, cv::Scalar(4000));
        d.setTo(cv::Scalar(2500 - mm_per_frame * k), t.truth);
        return d;
    };
    s.Init(t.rgb, depth_at(0), t.box);
    constexpr int kFrames = 10;
    for (int k = 1; k <= kFrames; ++k) s.Update(t.rgb, depth_at(k), t.box);
    const int next_bin = (2500 - mm_per_frame * (kFrames + 1)) / 100;
    if (histogram != nullptr) *histogram = s.DepthForeground();
    return DepthPeakBin(s) - next_bin;
}

TEST(Segmentation, TheForegroundDepthHistogramFollowsANearingTarget) {
    std::vector<float> followed, learnt;
    EXPECT_LE(std::abs(PeakLagBins(true, 150, &followed)), 1);
    EXPECT_GE(PeakLagBins(false, 150), 4);  // still nearer the depths it was learnt at
    // Shifting keeps the histogram's mass (normalised: 1).
    EXPECT_NEAR(std::accumulate(followed.begin(), followed.end(), 0.0), 1.0, 1e-4);
    // A still target: the same histogram, bin for bin.
    EXPECT_EQ(PeakLagBins(true, 0, &followed), 0);
    PeakLagBins(false, 0, &learnt);
    EXPECT_EQ(followed, learnt);
}

// What is not the target's motion is not followed: a jump of the peak beyond
// depth_fg_max_motion_bins in one update (the background where the target was, an occluder)
// and an update whose box has no depth. A followed update keeps the histogram's mass.
TEST(Segmentation, TheFollowedHistogramIgnoresJumpsAndMissingDepthAndKeepsItsMass) {
    SegmentationOptions o;
    o.depth_fg_follows_motion = true;
    o.depth_fg_max_motion_bins = 3.0f;
    TwoRegions t = MakeTwoRegions(true, 6);  // the target at 1200 mm: bin 12
    const auto with_target_at = [&](int mm) {
        cv::Mat d = t.depth.clone();
        d.setTo(cv::Scalar(mm), t.truth);
        return d;
    };
    {
        ColorDepthSegmenter s(o);
        s.Init(t.rgb, t.depth, t.box);
        s.Update(t.rgb, t.depth, t.box);
        s.Update(t.rgb, with_target_at(700), t.box);  // five bins nearer in one frame
        EXPECT_EQ(DepthPeakBin(s), 12);
        s.Update(t.rgb, with_target_at(700), t.box);  // and still there: no motion
        EXPECT_EQ(DepthPeakBin(s), 12);
    }
    {
        // Nearing a bin a frame, then a frame whose box has depth on only 40% of its pixels
        // (the target one bin nearer again there): no measurement, so no shift. The followed
        // histogram is then the unfollowed blend of the same frames, shifted by what the two
        // measured frames gave; with the third frame taken as a measurement it would move on.
        const auto run = [&](bool follow, bool partial) {
            SegmentationOptions q = o;
            q.depth_fg_follows_motion = follow;
            ColorDepthSegmenter s(q);
            s.Init(t.rgb, t.depth, t.box);
            s.Update(t.rgb, with_target_at(1100), t.box);
            s.Update(t.rgb, with_target_at(1000), t.box);
            cv::Mat third = with_target_at(900);
            if (partial) {
                const cv::Rect box(t.box);
                third(cv::Rect(box.x, box.y, box.width * 6 / 10, box.height)).setTo(0);
            }
            s.Update(t.rgb, third, t.box);
            return s;
        };
        const ColorDepthSegmenter gap = run(true, true), measured = run(true, false);
        EXPECT_NEAR(
            std::accumulate(gap.DepthForeground().begin(), gap.DepthForeground().end(), 0.0), 1.0,
            1e-4);
        // The partial frame moved the followed histogram less than a measured one: its mean
        // bin stays farther (taken as a measurement it would be the same, the 40% with depth
        // peaking where the whole box does).
        const auto mean_bin = [](const std::vector<float>& h) {
            double sum = 0, moment = 0;
            for (size_t i = 0; i < h.size(); ++i) {
                sum += h[i];
                moment += h[i] * static_cast<double>(i);
            }
            return moment / sum;
        };
        EXPECT_GT(mean_bin(gap.DepthForeground()), mean_bin(measured.DepthForeground()) + 0.2);
    }
}

// depth_soft_bins: a depth counts into the two bins whose centres it lies between. The target
// learnt at 1540 mm in front of a background that is half at 1450 mm (the next bin down) and
// half far away, then read at depths across the bin edge at 1500 mm.
std::vector<float> PriorAcross(bool soft, int from_mm, int to_mm, ColorDepthSegmenter* out) {
    SegmentationOptions o;
    o.depth_soft_bins = soft;
    ColorDepthSegmenter s(o);
    TwoRegions t = MakeTwoRegions(true, 7);
    cv::Mat d(100, 100, CV_16UC1, cv::Scalar(3000));
    d(cv::Rect(0, 0, 50, 100)).setTo(cv::Scalar(1450));
    d.setTo(cv::Scalar(1540), t.truth);
    s.Init(t.rgb, d, t.box);
    cv::Mat row(1, to_mm - from_mm + 1, CV_16UC1);
    for (int mm = from_mm; mm <= to_mm; ++mm) row.at<uint16_t>(0, mm - from_mm) = mm;
    const cv::Mat p = s.DepthPrior(row);
    if (out != nullptr) *out = s;
    return std::vector<float>(p.begin<float>(), p.end<float>());
}

float LargestStep(const std::vector<float>& p) {
    float step = 0;
    for (size_t i = 1; i < p.size(); ++i) step = std::max(step, std::abs(p[i] - p[i - 1]));
    return step;
}

TEST(Segmentation, SoftDepthBinsReadTheForegroundSmoothlyAcrossABinEdge) {
    // 1 mm steps from 1400 to 1600: index i is depth 1400 + i.
    const std::vector<float> hard = PriorAcross(false, 1400, 1600, nullptr);
    const std::vector<float> soft = PriorAcross(true, 1400, 1600, nullptr);
    // One bin: the prior jumps at the edge, and the target 50 mm nearer than where it was
    // learnt reads as background.
    EXPECT_GT(LargestStep(hard), 0.5f);
    EXPECT_LT(hard[90], 0.1f);  // 1490 mm
    // Two bins: no step larger than a few hundredths per mm, and 1490 mm still leans to the
    // target; where it was learnt both read it as the target.
    EXPECT_LT(LargestStep(soft), 0.05f);
    EXPECT_GT(soft[90], 0.5f);
    EXPECT_GT(hard[140], 0.9f);  // 1540 mm
    EXPECT_GT(soft[140], 0.9f);
    // The background's own depth reads as background both ways.
    EXPECT_LT(hard[50], 0.1f);  // 1450 mm
    EXPECT_LT(soft[50], 0.3f);
}

TEST(Segmentation, SoftDepthBinsAreOneBinAtTheCentresAndSplitByDistanceBetween) {
    // Depths exactly at bin centres (target 1250 mm, background 3050 mm) count into their own
    // bin alone: the same histograms either way.
    TwoRegions t = MakeTwoRegions(true, 8);
    t.depth.setTo(cv::Scalar(3050));
    t.depth.setTo(cv::Scalar(1250), t.truth);
    SegmentationOptions hard_options, soft_options;
    soft_options.depth_soft_bins = true;
    ColorDepthSegmenter hard(hard_options), soft(soft_options);
    hard.Init(t.rgb, t.depth, t.box);
    soft.Init(t.rgb, t.depth, t.box);
    EXPECT_EQ(hard.DepthForeground(), soft.DepthForeground());
    EXPECT_EQ(hard.DepthBackground(), soft.DepthBackground());
    // Elsewhere a depth's weight is split between the two centres so that the histogram's
    // mean is the depth itself, in bins from the first centre: with no regulariser and a flat
    // window, a patch all at 1540 mm puts 0.1 in bin 14 and 0.9 in bin 15 (mean 14.9).
    SegmentationOptions flat;
    flat.depth_soft_bins = true;
    flat.histogram_regulariser = 0;
    flat.depth_fg_window_sigma_bins = 1e6f;
    const auto histograms_at = [&](SegmentationOptions o, int mm) {
        ColorDepthSegmenter s(o);
        t.depth.setTo(cv::Scalar(mm));
        s.Init(t.rgb, t.depth, t.box);
        return std::make_pair(s.DepthForeground(), s.DepthBackground());
    };
    const auto [fg, bg] = histograms_at(flat, 1540);
    EXPECT_NEAR(fg[14], 0.1, 1e-5);
    EXPECT_NEAR(fg[15], 0.9, 1e-5);
    double mean = 0;
    for (size_t i = 0; i < bg.size(); ++i) mean += static_cast<double>(i) * bg[i];
    EXPECT_NEAR(mean, 14.9, 1e-4);
    // Beyond the first and the last centre, one bin: 10 mm (with depth_min_mm 0) all in bin 0,
    // 12 m all in the last of 10 bins.
    flat.depth_bins = 10;
    flat.depth_min_mm = 0;
    EXPECT_NEAR(histograms_at(flat, 10).first[0], 1.0, 1e-5);
    EXPECT_NEAR(histograms_at(flat, 12000).second[9], 1.0, 1e-5);
}

}  // namespace
}  // namespace rgbdbench::otr
