// Reading a tracker result's per-frame diagnostics by name, for the otr and preimage tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <rgbdbench/plugin.hpp>
#include <string>

namespace rgbdbench::otr::testing {

// The value of the diagnostic called name in r; a test failure and NaN when r has none.
inline double Diagnostic(const TrackResult& r, const std::string& name) {
    for (const auto& [key, value] : r.diagnostics)
        if (key == name) return value;
    ADD_FAILURE() << "no diagnostic " << name;
    return std::nan("");
}

}  // namespace rgbdbench::otr::testing
