// Reading a triangle mesh from a PLY file (ASCII or binary little-endian): vertex x, y, z,
// optional nx, ny, nz, optional red, green, blue (uchar); faces as vertex-index lists
// (polygons are split into fans). Other properties and elements are skipped.
#pragma once

#include <filesystem>

#include "harness/synth/Mesh.h"

namespace rgbdbench::synth {

// One white material; vertex colours (grey when absent) give the albedo. Normals are computed
// from the faces when the file has none. Throws harness::Error naming the file (and line for
// ASCII) for anything it cannot read.
Mesh ReadPlyMesh(const std::filesystem::path& file);

}  // namespace rgbdbench::synth
