// Where the build put the plugins under test (compile definitions set by CMakeLists.txt).
#pragma once

namespace rgbdbench::tests {

inline constexpr const char* kOpenCvPluginPath = RGBDBENCH_OPENCV_PLUGIN_PATH;
inline constexpr const char* kExamplePluginPath = RGBDBENCH_EXAMPLE_PLUGIN_PATH;

}  // namespace rgbdbench::tests
