cmake_minimum_required(VERSION 3.22)
project(rgbdbench VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: every number we publish comes from an optimised build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RGBDBENCH_BUILD_TESTS "Build the tests" ON)
option(RGBDBENCH_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)
option(RGBDBENCH_BUILD_BENCH "Build the Google Benchmark timings in bench/ (not run by ctest)" ON)
option(RGBDBENCH_BUILD_TOOLS "Build the measuring and drawing programs in tools/ (no test runs them)" ON)

# The CLI lands at build/rgbdbench, plugins in build/plugins/ (the CLI looks there by default).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(RGBDBENCH_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)

# The small public data the main job and the golden tests need ships in data/ (data/README.md).
set(RGBDBENCH_DATA_DIR ${PROJECT_SOURCE_DIR}/data)
# Large real data kept outside the repository (PTB bag1 and its reference boxes); the tests and
# benchmarks that read it skip with a message when the folder is absent. Default: shared/data in
# the folder that holds the repository.
get_filename_component(rgbdbench_parent_dir ${PROJECT_SOURCE_DIR} DIRECTORY)
set(RGBDBENCH_SHARED_DATA_DIR "${rgbdbench_parent_dir}/shared/data" CACHE PATH
    "Folder with large real data for tests and benchmarks (ptb/bag1, ptb/results)")

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio tracking)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_compile_options(-Wall -Wextra -Wpedantic)
# CI builds with warnings as errors (.ci/run); off by default so that a newer compiler's new
# warning never stops a user's build.
option(RGBDBENCH_WERROR "Treat compiler warnings as errors" OFF)
if(RGBDBENCH_WERROR)
  add_compile_options(-Werror)
endif()

include(cmake/RgbdbenchPlugin.cmake)
include(cmake/RgbdbenchLayers.cmake)

# The version, from project(VERSION) above and nowhere else: <rgbdbench/version.h>
# (rgbdbench::kVersion), generated into the build tree for the targets that report it.
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/generated/rgbdbench/version.h @ONLY)
add_library(rgbdbench_version INTERFACE)
target_include_directories(rgbdbench_version INTERFACE ${PROJECT_BINARY_DIR}/generated)

add_subdirectory(metrics)
add_subdirectory(harness)
add_subdirectory(trackers)

if(RGBDBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(RGBDBENCH_BUILD_TOOLS OR RGBDBENCH_BUILD_BENCH)  # bench/ reads sequences through tools/
  add_subdirectory(tools)
endif()
if(RGBDBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(RGBDBENCH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/Install.cmake)
