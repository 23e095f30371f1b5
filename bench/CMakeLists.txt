# Google Benchmark timings of the tracker components (built, never run by ctest):
#   build/bench/otr_bench [--benchmark_filter=...]
# Single-threaded: the benchmark's main turns OpenCV's own threading off.
find_package(benchmark REQUIRED)
# bench/'s own reading of benchmark sequences (through the harness's loaders).
add_library(rgbdbench_bench_frames STATIC SequenceFrames.cpp)
target_link_libraries(rgbdbench_bench_frames PUBLIC rgbdbench_harness rgbdbench::plugin_api)
add_executable(otr_bench OtrBench.cpp)
target_link_libraries(otr_bench PRIVATE rgbdbench_otr_tracker rgbdbench_bench_frames
                                        benchmark::benchmark)
target_compile_definitions(otr_bench PRIVATE
  RGBDBENCH_SHARED_DATA_DIR="${RGBDBENCH_SHARED_DATA_DIR}")
set_target_properties(otr_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# The paper's Fig. 3 claim measured on the rendered suite (in-process, not a Google Benchmark):
#   build/bench/preimage_mask_iou cache/synth-default
add_executable(preimage_mask_iou PreimageMaskIou.cpp)
target_link_libraries(preimage_mask_iou PRIVATE rgbdbench_otr_tracker rgbdbench_bench_frames
                                                nlohmann_json::nlohmann_json)
target_compile_definitions(preimage_mask_iou PRIVATE
  RGBDBENCH_SHARED_DATA_DIR="${RGBDBENCH_SHARED_DATA_DIR}")
set_target_properties(preimage_mask_iou PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# A picture of an exported pre-image (export_model_path's PLY), e.g. for docs/images/:
#   build/bench/render_surfel_ply results/.../box_turn.ply docs/images/preimage_box_turn.png
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_executable(render_surfel_ply RenderSurfelPly.cpp)
target_link_libraries(render_surfel_ply PRIVATE opencv_imgcodecs opencv_imgproc Eigen3::Eigen)
set_target_properties(render_surfel_ply PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# Issue 18: the full OTR's per-frame thread CPU time and surfel count per 100 frames:
#   build/bench/otr_cost_over_length SEQUENCES_DIR [PARAMETERS_JSON] [GROUND_TRUTH_DIR] [BLOCK]
add_executable(otr_cost_over_length OtrCostOverLength.cpp)
target_link_libraries(otr_cost_over_length PRIVATE rgbdbench_otr_tracker rgbdbench_bench_frames
                                                   nlohmann_json::nlohmann_json)
target_compile_definitions(otr_cost_over_length PRIVATE
  RGBDBENCH_SHARED_DATA_DIR="${RGBDBENCH_SHARED_DATA_DIR}")
set_target_properties(otr_cost_over_length PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
