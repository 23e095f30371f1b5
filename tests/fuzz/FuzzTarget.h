// What every fuzz target shares: the input as a string, and the rule that the only acceptable
// way for a parser to refuse input is harness::Error (which the CLI prints as one line). Any
// other exception, a crash or a sanitizer report is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "harness/common/Error.h"

namespace rgbdbench::fuzz {

template <class Parse>
int RunParser(const uint8_t* data, size_t size, Parse&& parse) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        parse(text);
    } catch (const harness::Error&) {
        // A clear refusal: fine.
    }
    return 0;
}

}  // namespace rgbdbench::fuzz
