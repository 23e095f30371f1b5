// The size of an image file read from its header (PNG IHDR, JPEG SOF), without decoding it:
// loading a dataset records every sequence's image size (the VOT toolkit bounds overlaps by it)
// at the cost of a few bytes per sequence. Other formats are decoded with OpenCV.
#pragma once

#include <filesystem>

#include "metrics/Box.h"

namespace rgbdbench::harness {

// Throws Error naming the file when it is missing, truncated or not an image.
metrics::ImageSize ReadImageSize(const std::filesystem::path& path);

}  // namespace rgbdbench::harness
