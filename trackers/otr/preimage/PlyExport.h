// The reconstructed target as a point-cloud PLY (ASCII: position, normal, colour, radius,
// confidence per surfel, in object coordinates), for a person to look at (MeshLab, CloudCompare).
#pragma once

#include <string>

#include "SurfelModel.h"

namespace rgbdbench::preimage {

// Creates the parent folders. Throws std::runtime_error naming path when it cannot write.
void WriteSurfelPly(const std::string& path, const SurfelModel& model);

}  // namespace rgbdbench::preimage
