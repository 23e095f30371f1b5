// Rendering a suite to disk in the PTB layout (so the PTB loader reads it unchanged), plus what
// PTB lacks: per-frame target masks (mask/), object poses (poses.txt), visible fractions
// (visibility.txt), categories.json and a stamp (synth.json) naming generator version, suite,
// seed and parameters, so that a stale cache is never mistaken for a current one.
//
// Per sequence: rgb/r-<ts>-<id>.png, depth/d-<ts>-<id>.png (bit-rotated mm, Kinect v1 model),
// mask/m-<id>.png (255 = visible target pixel), frames.json (K, timestamps, ids, length),
// init.txt, <seq>.txt (x,y,w,h = bounding box of the mask, NaN,NaN,NaN,NaN when the visible
// fraction is below the threshold), poses.txt (camera-from-object [R|t], 12 numbers
// row-major, metres), visibility.txt (visible pixels / pixels the target would cover alone).
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "harness/synth/KinectDepthModel.h"
#include "harness/synth/Rasterizer.h"
#include "harness/synth/Suite.h"

namespace rgbdbench::synth {

// Bump when the rendering changes in any way, so that cached suites are re-rendered.
constexpr int kSynthGeneratorVersion = 2;

struct SynthParams {
    uint32_t seed = 1;
    KinectDepthParams depth;            // ExactDepthParams() for metric-exact depth
    double rgb_noise_sigma = 2.0;       // sensor noise on the colour image, grey levels
    double visibility_threshold = 0.1;  // visible fraction below this: ground truth NaN
    int min_visible_px = 20;            // fewer visible pixels than this: ground truth NaN
    int threads = 0;                    // sequences rendered in parallel; 0 = all cores
};

// The stamp's content: generator, version, suite, seed and every parameter.
nlohmann::json SynthStamp(const std::string& suite, const SynthParams& params);

struct SequenceTruth {
    cv::Mat mask;  // CV_8UC1, 255 = visible target pixel
    double visible_fraction = 0;
    bool visible = false;  // visible_fraction >= threshold and enough pixels
    cv::Rect box;          // bounding box of mask when visible
};

// The ground truth of one rendered frame (mask from the object ids, visibility from the
// target's silhouette rendered alone).
SequenceTruth ComputeTruth(const FrameScene& scene, const RenderedFrame& frame, const Mesh& target,
                           const SynthParams& params);

// Writes one sequence into folder (created). Throws harness::Error when the target is not
// visible in frame 1 (no initial box) or a file cannot be written.
void WriteSyntheticSequence(const SequenceScript& script, const std::filesystem::path& folder,
                            const SynthParams& params);

// Renders every sequence of the suite into out_dir (in parallel), then categories.json and
// synth.json last. Returns the wall-clock seconds.
double SynthesizeSuite(const std::string& suite, const std::filesystem::path& out_dir,
                       const SynthParams& params, std::ostream& log);

// True when out_dir holds a complete rendering with exactly this stamp.
bool IsSuiteCurrent(const std::filesystem::path& out_dir, const std::string& suite,
                    const SynthParams& params);

// Renders the suite into out_dir unless it is current. Renders into a sibling temporary folder
// ".<name>.partial-<pid>" and swaps it in, so an interrupted render never leaves a folder that
// looks complete; such folders left by killed renders are removed by the next render (while it
// holds the render lock). Never deletes what a render did not write: refuses (Error naming the
// entries) to replace a non-empty folder that has no synth.json, or one holding anything beside
// the files of the sequences its stamp lists (a user's notes, a run's results). Returns true
// when it rendered. force: render even when current.
bool EnsureSynthesizedSuite(const std::filesystem::path& out_dir, const std::string& suite,
                            const SynthParams& params, std::ostream& log, bool force = false);

}  // namespace rgbdbench::synth
