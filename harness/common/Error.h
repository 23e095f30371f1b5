// The harness's one exception type. Messages name what was wrong and where (file:line, JSON
// path, plugin); the CLI prints them as a single line.
#pragma once

#include <stdexcept>
#include <string>

namespace rgbdbench::harness {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace rgbdbench::harness
