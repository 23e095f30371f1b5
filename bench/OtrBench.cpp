// Per-frame costs of the OTR-3D-VS components at bag1's geometry (640x480 frame, 180x192 px
// target -> 200x200 px template, 4 px cells, 50x50 cells, 29 feature channels with colour
// names), on synthetic images, single-threaded.
//
//   BM_Features       fHOG + colour names + gray of one template patch
//   BM_Fhog           fHOG alone
//   BM_Learning       ADMM filter learning + channel reliability (29 channels)
//   BM_Localisation   feature FFTs + channel-weighted response + sub-pixel peak
//   BM_Scale          DSST estimate (33 scales)
//   BM_Segmentation   colour + depth segmentation with the MRF
//   BM_TrackerUpdate  one whole OtrTracker::Update
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "OtrTracker.h"
#include "core/ColorNames.h"
#include "core/CorrelationFilter.h"
#include "core/Features.h"
#include "core/Fhog.h"
#include "core/ScaleEstimator.h"
#include "core/Segmentation.h"

namespace {

using namespace rgbdbench::otr;

const std::string kTable = std::string(RGBDBENCH_SHARED_DATA_DIR) + "/colornames/w2crs.txt";

std::shared_ptr<const ColorNamesTable> Table() {
    static const std::shared_ptr<const ColorNamesTable> table =
        std::filesystem::exists(kTable)
            ? std::make_shared<const ColorNamesTable>(ColorNamesTable::Load(kTable))
            : nullptr;
    return table;
}

cv::Mat Noise(cv::Size size, int type, int seed, double blur) {
    cv::RNG rng(seed);
    cv::Mat m(size, type);
    rng.fill(m, cv::RNG::UNIFORM, cv::Scalar::all(0), cv::Scalar::all(255));
    cv::GaussianBlur(m, m, cv::Size(0, 0), blur);
    return m;
}

// A 640x480 RGB-D frame with a textured 180x192 target at bag1's initial box.
struct Frame {
    cv::Mat rgb, depth;
    cv::Rect box{167, 247, 180, 192};
    Frame(int shift = 0) {
        rgb = Noise(cv::Size(640, 480), CV_8UC3, 1, 6.0);
        depth = cv::Mat(480, 640, CV_16UC1, cv::Scalar(3000));
        cv::Mat target = Noise(box.size(), CV_8UC3, 2, 2.0);
        const cv::Rect at = box + cv::Point(shift, shift / 2);
        target.copyTo(rgb(at));
        depth(at).setTo(1500);
    }
    RgbdbenchFrame Abi(int index) const {
        RgbdbenchFrame f{};
        f.width = rgb.cols;
        f.height = rgb.rows;
        f.rgb = rgb.data;
        f.rgb_stride_bytes = static_cast<int32_t>(rgb.step);
        f.depth = reinterpret_cast<const uint16_t*>(depth.data);
        f.depth_stride_bytes = static_cast<int32_t>(depth.step);
        f.frame_index = index;
        return f;
    }
};

const cv::Size kTemplate(200, 200);

void BM_Fhog(benchmark::State& state) {
    const cv::Mat patch = Noise(kTemplate, CV_8UC3, 3, 2.0);
    for (auto _ : state) benchmark::DoNotOptimize(ComputeFhog(patch, FhogOptions{}));
}
BENCHMARK(BM_Fhog)->Unit(benchmark::kMicrosecond);

void BM_Features(benchmark::State& state) {
    const cv::Mat patch = Noise(kTemplate, CV_8UC3, 3, 2.0);
    const FeatureExtractor features(FeatureOptions{}, Table());
    state.SetLabel(std::to_string(features.ChannelCount(false)) + " channels");
    for (auto _ : state) benchmark::DoNotOptimize(features.Extract(patch, cv::Mat()));
}
BENCHMARK(BM_Features)->Unit(benchmark::kMicrosecond);

std::vector<cv::Mat> Spectra(int seed) {
    const cv::Mat patch = Noise(kTemplate, CV_8UC3, seed, 2.0);
    const FeatureExtractor features(FeatureOptions{}, Table());
    const cv::Mat window = HannWindow(cv::Size(50, 50));
    std::vector<cv::Mat> channels = features.Extract(patch, cv::Mat());
    for (auto& c : channels) c = c.mul(window);
    return Fft(channels);
}

cv::Mat Mask() {
    cv::Mat m = cv::Mat::zeros(50, 50, CV_32F);
    m(cv::Rect(14, 13, 22, 24)).setTo(1.0f);
    return m;
}

void BM_Learning(benchmark::State& state) {
    const auto spectra = Spectra(4);
    const cv::Mat label = Fft(GaussianLabel(cv::Size(50, 50), 1.0));
    const cv::Mat mask = Mask();
    for (auto _ : state) {
        auto h = LearnConstrainedFilter(spectra, label, mask);
        benchmark::DoNotOptimize(ChannelReliability(spectra, h));
    }
}
BENCHMARK(BM_Learning)->Unit(benchmark::kMicrosecond);

void BM_Localisation(benchmark::State& state) {
    const auto spectra = Spectra(5);
    const auto h = LearnConstrainedFilter(spectra, Fft(GaussianLabel(cv::Size(50, 50), 1.0)),
                                          Mask());
    const auto w = ChannelReliability(spectra, h);
    const cv::Mat patch = Noise(kTemplate, CV_8UC3, 6, 2.0);
    const FeatureExtractor features(FeatureOptions{}, Table());
    std::vector<cv::Mat> channels = features.Extract(patch, cv::Mat());
    for (auto _ : state) benchmark::DoNotOptimize(FindPeak(WeightedResponse(Fft(channels), h, w)));
}
BENCHMARK(BM_Localisation)->Unit(benchmark::kMicrosecond);

void BM_Scale(benchmark::State& state) {
    const Frame f;
    ScaleEstimator dsst;
    const cv::Point2f centre(f.box.x + f.box.width / 2.0f, f.box.y + f.box.height / 2.0f);
    dsst.Init(f.rgb, centre, cv::Size2f(f.box.size()), 1.0f);
    for (auto _ : state) benchmark::DoNotOptimize(dsst.Estimate(f.rgb, centre, 1.0f));
}
BENCHMARK(BM_Scale)->Unit(benchmark::kMicrosecond);

void BM_Segmentation(benchmark::State& state) {
    cv::Mat rgb = Noise(kTemplate, CV_8UC3, 7, 3.0);
    cv::Mat depth(kTemplate, CV_16UC1, cv::Scalar(3000));
    const cv::Rect2f box(75, 74, 49, 52);
    depth(cv::Rect(box)).setTo(1500);
    ColourDepthSegmenter s;
    s.Init(rgb, depth, box);
    for (auto _ : state) benchmark::DoNotOptimize(s.Segment(rgb, depth, box));
}
BENCHMARK(BM_Segmentation)->Unit(benchmark::kMicrosecond);

void BM_TrackerUpdate(benchmark::State& state) {
    const Frame first, next(3);
    const std::string params =
        Table() ? "{\"color_names_path\": \"" + kTable + "\"}" : std::string("{}");
    OtrTracker tracker(params);
    tracker.Init(first.Abi(0), RgbdbenchBox{167, 247, 180, 192});
    int i = 1;
    for (auto _ : state) benchmark::DoNotOptimize(tracker.Update(next.Abi(i++)));
}
BENCHMARK(BM_TrackerUpdate)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    cv::setNumThreads(0);  // this process only: every figure is single-threaded
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
