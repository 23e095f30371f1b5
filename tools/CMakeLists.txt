# Programs that measure or draw something once, for docs/ and for looking at results (not
# benchmarks: bench/ times things; not tests: they assert nothing). Built into build/tools/.

# Reading benchmark sequences into plugin-ABI frames for in-process measurements (also used by
# bench/).
add_library(rgbdbench_sequence_frames STATIC SequenceFrames.cpp)
target_include_directories(rgbdbench_sequence_frames PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rgbdbench_sequence_frames PUBLIC rgbdbench_dataset rgbdbench::plugin_api)

# The paper's Fig. 3 claim measured on the rendered suite (the pre-image's projection against
# the segmentation as a learning mask, both against the exact masks):
#   build/tools/preimage_mask_iou ../cache/synth-default
add_executable(preimage_mask_iou PreimageMaskIou.cpp)
target_link_libraries(preimage_mask_iou PRIVATE rgbdbench_otr_tracker rgbdbench_sequence_frames
                                                nlohmann_json::nlohmann_json)

# A picture of an exported pre-image (export_model_path's PLY), e.g. for docs/images/:
#   build/tools/render_surfel_ply results/.../box_turn.ply docs/images/preimage_box_turn.png
add_executable(render_surfel_ply RenderSurfelPly.cpp)
target_link_libraries(render_surfel_ply PRIVATE opencv_imgcodecs opencv_imgproc Eigen3::Eigen)

# Issue 18: the tracker's per-frame thread CPU time, instructions and surfel count per 100 frames
# over a long sequence (the full OTR unless PARAMETERS_JSON says otherwise):
#   build/tools/otr_cost_over_length SEQUENCES_DIR [PARAMETERS_JSON] [GROUND_TRUTH_DIR] [BLOCK]
add_executable(otr_cost_over_length OtrCostOverLength.cpp)
target_link_libraries(otr_cost_over_length PRIVATE rgbdbench_otr_tracker rgbdbench_sequence_frames
                                                   nlohmann_json::nlohmann_json)

set_target_properties(preimage_mask_iou render_surfel_ply otr_cost_over_length PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
