#include "SurfelModel.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rgbdbench::preimage {

void SurfelModel::CheckInvariant() const {
    for (size_t i = 0; i < surfels.size(); ++i) {
        const Surfel& s = surfels[i];
        const bool ok = s.position.allFinite() && std::abs(s.normal.norm() - 1.0f) < 1e-3f &&
                        s.radius_m > 0 && s.confidence > 0;
        if (!ok) throw std::logic_error("surfel " + std::to_string(i) + " breaks the invariant");
    }
}

}  // namespace rgbdbench::preimage
