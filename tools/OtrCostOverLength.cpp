// Issue 18's measurement: does the per-frame cost of the OTR tracker grow with the length of a
// sequence? Runs the tracker (the plugin's defaults: the full OTR; PARAMETERS_JSON's keys
// override) over every sequence of a folder, one thread, and prints per block of frames the mean
// thread CPU time of an Update (ms), the largest surfel count of the pre-image, and, where the
// sequence has ground truth, the mean PASCAL overlap (PTB rules: both absent = 1). Then the
// issue's two ratios: the largest surfel count of the last third over that of the first third,
// and the mean Update time of the last third over the first third's.
//
//   build/tools/otr_cost_over_length SEQUENCES_DIR [PARAMETERS_JSON] [GROUND_TRUTH_DIR] [BLOCK]
//                                    [REPEATS]
//
// GROUND_TRUTH_DIR: <seq>.txt files of x1,y1,x2,y2 rows (a reference tracker's boxes, e.g.
// DAL's on PTB); BLOCK: frames per row (default 100). Thread CPU time is what the tracker
// itself spends; on a shared machine it is far steadier than wall-clock time, and the
// instructions retired (perf_event_open; 0 where the kernel refuses the counter) do not depend on
// the load at all. On a virtual machine without that counter, thread CPU time still varies by
// 20% and more from one run to the next (the host's other tenants, the clock): REPEATS (default
// 1) runs the sequence that many times and keeps each frame's smallest time, and checks that
// every repeat tracked identically (the tracker is deterministic).
//
// Where no counter is available, valgrind's callgrind counts the instructions exactly. The whole
// run under callgrind is slow (about 20 s per update on the development VM, four and a half
// hours for bag1 forward-backward-forward), so with RGBDBENCH_CALLGRIND_EVERY=K in the
// environment only every K-th update is instrumented (the others run uninstrumented, several
// times faster) and each instrumented update's count goes to a file of its own, labelled with
// its index (a no-op outside valgrind); one command line:
//
//   RGBDBENCH_CALLGRIND_EVERY=5 valgrind --tool=callgrind --instr-atstart=no
//       --callgrind-out-file=cg.%p build/tools/otr_cost_over_length SEQUENCES_DIR '' GT_DIR
//
// then `grep -H '^summary:' cg.*.*` lists the instructions of updates K, 2K, 3K, ...
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#define CALLGRIND_ZERO_STATS
#define CALLGRIND_DUMP_STATS_AT(label) ((void)(label))
#endif

#include "InstructionCounter.h"
#include "OtrTracker.h"
#include "SequenceFrames.h"
#include "ThreadCpuTime.h"
#include "harness/dataset/Dataset.h"
#include "harness/dataset/FrameLoader.h"
#include "metrics/Overlap.h"

namespace {

using namespace rgbdbench;

double Diagnostic(const TrackResult& r, const std::string& name) {
    for (const auto& [key, value] : r.diagnostics)
        if (key == name) return value;
    return 0;
}

struct Frame {
    double cpu_ms = 0;
    double minstructions = 0;  // millions of instructions of the Update
    double surfels = 0;
    double overlap = -1;  // -1: not scored
};

double Mean(const std::vector<Frame>& f, size_t a, size_t b, double Frame::*field) {
    double sum = 0;
    int n = 0;
    for (size_t i = a; i < b; ++i)
        if (f[i].*field >= 0) sum += f[i].*field, ++n;
    return n > 0 ? sum / n : -1;
}

double Max(const std::vector<Frame>& f, size_t a, size_t b, double Frame::*field) {
    double m = 0;
    for (size_t i = a; i < b; ++i) m = std::max(m, f[i].*field);
    return m;
}

// A command-line count: a whole number >= 1, or an error naming the argument.
int PositiveCount(const std::string& name, const std::string& text) {
    size_t used = 0;
    int value = 0;
    try {
        value = std::stoi(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || value < 1)
        throw std::invalid_argument(name + ": '" + text + "' is not a whole number >= 1");
    return value;
}

// One run of the tracker over the sequence: per update its thread CPU time, instructions,
// surfel count and overlap.
std::vector<Frame> Track(const harness::Sequence& seq, const nlohmann::json& params,
                         int callgrind_every) {
    otr::OtrTracker tracker(params.dump());
    harness::FrameLoader loader(seq);
    const harness::Frame first = loader.Load(0);
    const metrics::Box& b = seq.init_box;
    tracker.Init(tools::AbiFrame(first, seq), RgbdbenchBox{b.x, b.y, b.w, b.h});
    std::vector<Frame> frames;
    const tools::InstructionCounter counter;
    for (int i = 1; i < seq.FrameCount(); ++i) {
        const harness::Frame frame = loader.Load(i);
        const bool instrumented = callgrind_every > 0 && i % callgrind_every == 0;
        if (instrumented) {  // the count starts from zero at this update
            CALLGRIND_START_INSTRUMENTATION;
            CALLGRIND_ZERO_STATS;
        }
        const uint64_t n0 = counter.Read();
        const double t0 = tools::ThreadCpuMs();
        const TrackResult r = tracker.Update(tools::AbiFrame(frame, seq));
        Frame f;
        f.cpu_ms = tools::ThreadCpuMs() - t0;
        if (instrumented) {  // dumped while instrumented: stopping first would lose the count
            const std::string label = seq.name + " update " + std::to_string(i);
            CALLGRIND_DUMP_STATS_AT(label.c_str());
            CALLGRIND_STOP_INSTRUMENTATION;
        }
        f.minstructions = static_cast<double>(counter.Read() - n0) * 1e-6;
        f.surfels = Diagnostic(r, "surfel_count");
        if (seq.HasGroundTruth()) {
            const metrics::MaybeBox prediction =
                r.present ? metrics::MaybeBox(metrics::Box{r.box.x, r.box.y, r.box.w, r.box.h})
                          : std::nullopt;
            f.overlap =
                metrics::ComputePascalOverlap(seq.ground_truth[static_cast<size_t>(i)], prediction,
                                              metrics::PixelConvention::kContinuous, true)
                    .value_or(-1);
        }
        frames.push_back(f);
    }
    return frames;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || argc > 6) {
        std::cerr << "usage: " << argv[0]
                  << " SEQUENCES_DIR [PARAMETERS_JSON] [GROUND_TRUTH_DIR] [BLOCK] [REPEATS]\n";
        return 2;
    }
    cv::setNumThreads(0);
    try {
        nlohmann::json params = nlohmann::json::object();
        if (argc >= 3 && std::string(argv[2]).size() > 0)
            params.update(nlohmann::json::parse(argv[2]));
        harness::DatasetOptions options;
        options.path = argv[1];
        if (argc >= 4 && std::string(argv[3]).size() > 0) {
            options.ground_truth_dir = argv[3];
            options.ground_truth_format = harness::BoxFormat::kX1Y1X2Y2;
        }
        const int block = argc >= 5 ? PositiveCount("BLOCK", argv[4]) : 100;
        const int repeats = argc >= 6 ? PositiveCount("REPEATS", argv[5]) : 1;
        const char* every = std::getenv("RGBDBENCH_CALLGRIND_EVERY");
        const int callgrind_every =
            every != nullptr ? PositiveCount("RGBDBENCH_CALLGRIND_EVERY", every) : 0;
        std::printf("parameters: %s\n", params.dump().c_str());
        for (const harness::Sequence& seq : harness::LoadDataset(options)) {
            std::vector<Frame> frames;
            for (int repeat = 0; repeat < repeats; ++repeat) {
                std::vector<Frame> run = Track(seq, params, callgrind_every);
                if (repeat == 0) {
                    frames = std::move(run);
                    continue;
                }
                for (size_t i = 0; i < frames.size(); ++i) {
                    if (run[i].surfels != frames[i].surfels || run[i].overlap != frames[i].overlap)
                        throw std::runtime_error("repeat " + std::to_string(repeat + 1) +
                                                 " tracked differently at frame " +
                                                 std::to_string(i + 1) + " of " + seq.name);
                    frames[i].cpu_ms = std::min(frames[i].cpu_ms, run[i].cpu_ms);
                    frames[i].minstructions =
                        std::min(frames[i].minstructions, run[i].minstructions);
                }
            }
            std::printf(
                "\n%s (%zu updates, fastest of %d runs per frame)\n%-12s %10s %10s %10s %10s\n",
                seq.name.c_str(), frames.size(), repeats, "frames", "CPU ms", "M instr.", "surfels",
                "overlap");
            for (size_t a = 0; a < frames.size(); a += static_cast<size_t>(block)) {
                const size_t e = std::min(frames.size(), a + static_cast<size_t>(block));
                std::printf(
                    "%5zu-%-6zu %10.1f %10.0f %10.0f %10.3f\n", a + 1, e,
                    Mean(frames, a, e, &Frame::cpu_ms), Mean(frames, a, e, &Frame::minstructions),
                    Max(frames, a, e, &Frame::surfels), Mean(frames, a, e, &Frame::overlap));
            }
            const size_t third = frames.size() / 3;
            if (third == 0) continue;
            const size_t n = frames.size();
            const double s0 = Max(frames, 0, third, &Frame::surfels);
            const double s2 = Max(frames, n - third, n, &Frame::surfels);
            const double t0 = Mean(frames, 0, third, &Frame::cpu_ms);
            const double t2 = Mean(frames, n - third, n, &Frame::cpu_ms);
            const double i0 = Mean(frames, 0, third, &Frame::minstructions);
            const double i2 = Mean(frames, n - third, n, &Frame::minstructions);
            std::printf(
                "all: CPU %.1f ms/frame, %.0f M instructions/frame, overlap %.3f\n"
                "last third / first third: largest surfel count %.0f / %.0f = %.2f, CPU per "
                "frame %.1f / %.1f = %.2f, instructions per frame %.0f / %.0f M = %.2f\n",
                Mean(frames, 0, n, &Frame::cpu_ms), Mean(frames, 0, n, &Frame::minstructions),
                Mean(frames, 0, n, &Frame::overlap), s2, s0, s0 > 0 ? s2 / s0 : 0.0, t2, t0,
                t0 > 0 ? t2 / t0 : 0.0, i2, i0, i0 > 0 ? i2 / i0 : 0.0);
        }
    } catch (const std::exception& e) {
        std::cerr << "otr_cost_over_length: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
