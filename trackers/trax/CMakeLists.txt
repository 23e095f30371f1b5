# The "trax" plugin (build/plugins/librgbdbench_trax.so): external trackers over TraX.
# The session (process + client) is a library of its own for the protocol tests.
add_library(rgbdbench_trax_client STATIC TraxClient.cpp TrackerProcess.cpp)
set_target_properties(rgbdbench_trax_client PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(rgbdbench_trax_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rgbdbench_trax_client PUBLIC rgbdbench_trax_protocol)

rgbdbench_add_plugin(rgbdbench_trax SOURCES
  TraxPlugin.cpp
  TraxParameters.cpp
  TraxTracker.cpp)
target_link_libraries(rgbdbench_trax PRIVATE
  rgbdbench_trax_client rgbdbench_tracker_common opencv_core nlohmann_json::nlohmann_json)
