#include "SynthFixture.h"

#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "TestData.h"

namespace rgbdbench::testing {

namespace fs = std::filesystem;

namespace {

TemporaryFolder& Root() {
    static TemporaryFolder folder("synth");
    return folder;
}

// The folder ctest's fixture rendered (RGBDBENCH_SYNTH_FIXTURE/<name>) when it holds exactly
// this rendering, else a fresh rendering in a temporary folder.
fs::path RenderedOnce(const std::string& name, const synth::SynthParams& params) {
    if (const char* fixture = std::getenv("RGBDBENCH_SYNTH_FIXTURE")) {
        const fs::path dir = fs::path(fixture) / name;
        if (synth::IsSuiteCurrent(dir, "smoke", params)) return dir;
    }
    const fs::path out = Root().Path() / name;
    std::ostringstream log;
    synth::SynthesizeSuite("smoke", out, params, log);
    return out;
}

}  // namespace

const fs::path& SmokeSuiteDir() {
    static const fs::path dir = RenderedOnce("smoke", synth::SynthParams{});
    return dir;
}

const fs::path& ExactSmokeSuiteDir() {
    static const fs::path dir = [] {
        synth::SynthParams params;
        params.depth = synth::ExactDepthParams();
        return RenderedOnce("smoke_exact", params);
    }();
    return dir;
}

std::vector<std::string> ReadLines(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot open " + file.string());
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::vector<double> ReadVisibility(const fs::path& sequence_dir) {
    std::vector<double> values;
    for (const std::string& line : ReadLines(sequence_dir / "visibility.txt"))
        values.push_back(std::stod(line));
    return values;
}

std::vector<Eigen::Isometry3d> ReadPoses(const fs::path& sequence_dir) {
    std::vector<Eigen::Isometry3d> poses;
    for (const std::string& line : ReadLines(sequence_dir / "poses.txt")) {
        std::istringstream in(line);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) in >> pose.matrix()(r, c);
        if (!in) throw std::runtime_error("bad pose line: " + line);
        poses.push_back(pose);
    }
    return poses;
}

cv::Mat ReadMask(const fs::path& sequence_dir, int frame_index) {
    const fs::path file = sequence_dir / "mask" / ("m-" + std::to_string(frame_index + 1) + ".png");
    cv::Mat mask = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    if (mask.empty()) throw std::runtime_error("cannot read " + file.string());
    return mask;
}

}  // namespace rgbdbench::testing
