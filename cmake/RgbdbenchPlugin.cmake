# rgbdbench_add_plugin(<target> SOURCES ...): a tracker plugin as a shared library in
# build/plugins/, named lib<target>.so, exporting only the ABI entry symbol.
function(rgbdbench_add_plugin target)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE rgbdbench::plugin_api)
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${RGBDBENCH_PLUGIN_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # Every plugin of the tree is installed (cmake/Install.cmake reads this list).
  set_property(GLOBAL APPEND PROPERTY RGBDBENCH_PLUGIN_TARGETS ${target})
endfunction()
