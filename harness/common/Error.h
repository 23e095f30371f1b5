// The harness's one exception type. Messages name what was wrong and where (file:line, JSON
// path, plugin); the CLI prints them as a single line.
#pragma once

#include <string.h>  // strerrordesc_np

#include <stdexcept>
#include <string>

namespace rgbdbench::harness {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The text of an errno value; thread-safe, unlike strerror() (jobs run on worker threads).
inline std::string ErrnoText(int error) {
    const char* text = strerrordesc_np(error);
    return text ? text : "error " + std::to_string(error);
}

}  // namespace rgbdbench::harness
