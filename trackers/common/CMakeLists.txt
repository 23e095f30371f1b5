# Header-only helpers shared by the tracker plugins (rgbdbench_tracker_common):
# ParameterTable.h, the strict JSON <-> parameter-struct mapping every plugin uses.
add_library(rgbdbench_tracker_common INTERFACE)
target_include_directories(rgbdbench_tracker_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rgbdbench_tracker_common INTERFACE
  rgbdbench::plugin_api nlohmann_json::nlohmann_json)
