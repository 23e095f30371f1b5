# Google Benchmark timings of the tracker components (built, never run by ctest):
#   build/bench/otr_bench [--benchmark_filter=...]
# Single-threaded: the benchmark's main turns OpenCV's own threading off.
find_package(benchmark REQUIRED)
add_executable(otr_bench OtrBench.cpp)
# Sequences are read through tools/' rgbdbench_sequence_frames (the harness's loaders).
target_link_libraries(otr_bench PRIVATE rgbdbench_otr_tracker rgbdbench_sequence_frames
                                        benchmark::benchmark)
target_compile_definitions(otr_bench PRIVATE
  RGBDBENCH_SHARED_DATA_DIR="${RGBDBENCH_SHARED_DATA_DIR}")
set_target_properties(otr_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
