// Per-frame costs of the OTR-3D-VS components at bag1's geometry (640x480 frame, 180x192 px
// target -> 200x200 px template, 4 px cells, 50x50 cells, 29 feature channels with colour
// names), on synthetic images, single-threaded.
//
//   BM_Features       fHOG + colour names + gray of one template patch
//   BM_Fhog           fHOG alone
//   BM_Fft / BM_FftOpenCv  a forward and an inverse DFT of one 50x50 map with core/Fft.h
//                     (FFTW) and with cv::dft (what core/Fft.h replaced), for the ratio
//   BM_Learning       ADMM filter learning + channel reliability (29 channels)
//   BM_Localisation   feature FFTs + channel-weighted response + sub-pixel peak
//   BM_Scale          DSST estimate (33 scales)
//   BM_Segmentation   colour + depth segmentation with the MRF
//   BM_TrackerUpdate  one whole OtrTracker::Update with the plugin's default parameters (the
//                     full OTR), on the synthetic frame (a flat target)
//   BM_PreimageStep   the pre-image step (Preimage::Track: prediction, pre-processing, ICP,
//                     fusion, projection) per frame over a real sequence, PTB bag1 from
//                     ${RGBDBENCH_SHARED_DATA_DIR}/ptb/bag1 (skipped without it): the masks and
//                     centres come from an OTR-3D-VS run over the sequence, done once before
//                     timing; reports the per-frame median and 95th percentile (ms of thread
//                     CPU time) as counters, the fraction of frames whose fit passed and the
//                     final surfel count, and the median wall-clock ms of each stage; /0 with
//                     the defaults, /1 with plain LDLT (no degenerate-direction rule, no
//                     coverage test)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "OtrTracker.h"
#include "SequenceFrames.h"
#include "ThreadCpuTime.h"
#include "core/ColorNames.h"
#include "core/CorrelationFilter.h"
#include "core/Features.h"
#include "core/Fhog.h"
#include "core/ScaleEstimator.h"
#include "core/Segmentation.h"
#include "harness/dataset/FrameLoader.h"
#include "preimage/Preimage.h"

namespace {

using namespace rgbdbench::otr;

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

void BM_Fft(benchmark::State& state) {
    cv::Mat map(50, 50, CV_32F);
    cv::randu(map, -1.0f, 1.0f);
    for (auto _ : state) benchmark::DoNotOptimize(InverseFftReal(Fft(map)));
}
BENCHMARK(BM_Fft)->Unit(benchmark::kMicrosecond);

void BM_FftOpenCv(benchmark::State& state) {
    cv::Mat map(50, 50, CV_32F);
    cv::randu(map, -1.0f, 1.0f);
    cv::Mat spectrum, back;
    for (auto _ : state) {
        cv::dft(map, spectrum, cv::DFT_COMPLEX_OUTPUT);
        cv::idft(spectrum, back, cv::DFT_SCALE | cv::DFT_REAL_OUTPUT);
        benchmark::DoNotOptimize(back.data);
    }
}
BENCHMARK(BM_FftOpenCv)->Unit(benchmark::kMicrosecond);

void BM_Features(benchmark::State& state) {
    const cv::Mat patch = Noise(kTemplate, CV_8UC3, 3, 2.0);
    const FeatureExtractor features(FeatureOptions{}, ColorNamesTable::Embedded());
    state.SetLabel(std::to_string(features.ChannelCount(false)) + " channels");
    for (auto _ : state) benchmark::DoNotOptimize(features.Extract(patch, cv::Mat()));
}
BENCHMARK(BM_Features)->Unit(benchmark::kMicrosecond);

std::vector<cv::Mat> Spectra(int seed) {
    const cv::Mat patch = Noise(kTemplate, CV_8UC3, seed, 2.0);
    const FeatureExtractor features(FeatureOptions{}, ColorNamesTable::Embedded());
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
    const auto h =
        LearnConstrainedFilter(spectra, Fft(GaussianLabel(cv::Size(50, 50), 1.0)), Mask());
    const auto w = ChannelReliability(spectra, h);
    const cv::Mat patch = Noise(kTemplate, CV_8UC3, 6, 2.0);
    const FeatureExtractor features(FeatureOptions{}, ColorNamesTable::Embedded());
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
    ColorDepthSegmenter s;
    s.Init(rgb, depth, box);
    for (auto _ : state) benchmark::DoNotOptimize(s.Segment(rgb, depth, box));
}
BENCHMARK(BM_Segmentation)->Unit(benchmark::kMicrosecond);

void BM_TrackerUpdate(benchmark::State& state) {
    const Frame first, next(3);
    OtrTracker tracker("{}");
    tracker.Init(first.Abi(0), RgbdbenchBox{167, 247, 180, 192});
    int i = 1;
    for (auto _ : state) benchmark::DoNotOptimize(tracker.Update(next.Abi(i++)));
}
BENCHMARK(BM_TrackerUpdate)->Unit(benchmark::kMillisecond);

// bag1's frames with OTR-3D-VS's segmentation (image coordinates) and box centre per frame.
struct RecordedSequence {
    rgbdbench::harness::Sequence sequence;
    std::vector<rgbdbench::harness::Frame> frames;
    std::vector<cv::Mat> masks;
    std::vector<cv::Point2f> centres;
};

const RecordedSequence* Bag1() {
    static const std::unique_ptr<RecordedSequence> recorded =
        []() -> std::unique_ptr<RecordedSequence> {
        const std::filesystem::path folder = std::string(RGBDBENCH_SHARED_DATA_DIR) + "/ptb/bag1";
        if (!std::filesystem::exists(folder)) return nullptr;
        auto r = std::make_unique<RecordedSequence>();
        r->sequence = rgbdbench::tools::LoadSequences(folder).at(0);
        rgbdbench::harness::FrameLoader loader(r->sequence);
        const std::string params = rgbdbench::tools::OtrVariantParameters(false, std::string());
        OtrTracker tracker(params);
        for (int i = 0; i < r->sequence.FrameCount(); ++i) {
            rgbdbench::harness::Frame f = loader.Load(i);
            f.rgb = f.rgb.clone();  // the loader reuses its buffers
            f.depth = f.depth.clone();
            const RgbdbenchFrame abi = rgbdbench::tools::AbiFrame(f, r->sequence);
            RgbdbenchBox box;
            if (i == 0) {
                const auto& b = r->sequence.init_box;
                box = RgbdbenchBox{b.x, b.y, b.w, b.h};
                tracker.Init(abi, box);
            } else {
                const rgbdbench::TrackResult t = tracker.Update(abi);
                box = t.present ? t.box : RgbdbenchBox{};
            }
            r->frames.push_back(f);
            r->masks.push_back(tracker.LastMasks().segmentation);
            r->centres.emplace_back(static_cast<float>(box.x + box.w / 2),
                                    static_cast<float>(box.y + box.h / 2));
        }
        return r;
    }();
    return recorded.get();
}

using rgbdbench::tools::ThreadCpuMs;

void BM_PreimageStep(benchmark::State& state) {
    const RecordedSequence* seq = Bag1();
    if (seq == nullptr) {
        state.SkipWithError("no ptb/bag1 in RGBDBENCH_SHARED_DATA_DIR");
        return;
    }
    const auto& k = seq->sequence.intrinsics;
    const rgbdbench::preimage::PinholeCamera camera{
        static_cast<float>(k.fx), static_cast<float>(k.fy), static_cast<float>(k.cx),
        static_cast<float>(k.cy)};
    std::vector<double> ms;
    std::vector<double> stages[5];
    int passed = 0;
    size_t surfels = 0;
    for (auto _ : state) {
        // The tracker's own mapping of its parameters would be the same defaults; argument 1
        // turns the ICP's degenerate-direction rule and the coverage test off (plain LDLT; the
        // rule costs an eigen solve per iteration and a second, area-weighted prediction per
        // frame).
        rgbdbench::preimage::PreimageOptions options;
        if (state.range(0) == 1) {
            options.icp.degenerate_eigenvalue_ratio = 0;
            options.icp.min_model_coverage = 0;
        }
        rgbdbench::preimage::Preimage preimage(options);
        preimage.Init(seq->frames[0].rgb, seq->frames[0].depth, camera, seq->masks[0], 0);
        for (size_t i = 1; i < seq->frames.size(); ++i) {
            if (seq->masks[i].empty()) continue;  // OTR-3D-VS had lost the target
            const double t0 = ThreadCpuMs();
            const auto step = preimage.Track(seq->frames[i].rgb, seq->frames[i].depth, camera,
                                             seq->masks[i], seq->centres[i], static_cast<int>(i));
            ms.push_back(ThreadCpuMs() - t0);
            const double stage[5] = {step.ms.prediction, step.ms.preprocessing, step.ms.icp,
                                     step.ms.fusion, step.ms.projection};
            for (int k = 0; k < 5; ++k) stages[k].push_back(stage[k]);
            passed += step.fitted ? 1 : 0;
        }
        surfels = preimage.Model().surfels.size();
    }
    std::sort(ms.begin(), ms.end());
    if (ms.empty()) return;
    state.counters["median_ms"] = ms[ms.size() / 2];
    state.counters["p95_ms"] = ms[std::min(ms.size() - 1, ms.size() * 95 / 100)];
    state.counters["passed"] = static_cast<double>(passed) / static_cast<double>(ms.size());
    state.counters["surfels"] = static_cast<double>(surfels);
    const char* names[5] = {"predict_ms", "prep_ms", "icp_ms", "fuse_ms", "project_ms"};
    for (int k = 0; k < 5; ++k) {
        std::sort(stages[k].begin(), stages[k].end());
        state.counters[names[k]] = stages[k][stages[k].size() / 2];  // median, wall clock
    }
}
BENCHMARK(BM_PreimageStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
    cv::setNumThreads(0);  // this process only: every figure is single-threaded
#if defined(__GLIBC__)
    // The benchmarks run on the main thread, whose heap glibc trims: each iteration's
    // temporaries (29 spectra of 20 KB in a localisation) would go back to the kernel and be
    // faulted in again, and page faults would be half of some figures (localisation 1.17 ms
    // instead of 0.32). The harness's jobs run on worker threads, whose heaps keep freed memory
    // (its fps do not change with this setting), so the bench keeps it too.
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
