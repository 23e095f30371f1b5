// The smoke suite rendered once per test binary (with the default sensor model, and once more
// with exact depth), and small readers for the files the suite writer adds to the PTB layout.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "harness/synth/SuiteWriter.h"

namespace rgbdbench::testing {

// The smoke suite with default params, and with ExactDepthParams (what `synth --exact-depth`
// writes).
const std::filesystem::path& SmokeSuiteDir();
const std::filesystem::path& ExactSmokeSuiteDir();

std::vector<std::string> ReadLines(const std::filesystem::path& file);
std::vector<double> ReadVisibility(const std::filesystem::path& sequence_dir);
// poses.txt: camera-from-object per frame.
std::vector<Eigen::Isometry3d> ReadPoses(const std::filesystem::path& sequence_dir);
cv::Mat ReadMask(const std::filesystem::path& sequence_dir, int frame_index);

}  // namespace rgbdbench::testing
