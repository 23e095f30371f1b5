# The public plugin API: the C ABI header and the header-only C++ helper. Installed for plugin
# authors (find_package(rgbdbench) gives rgbdbench::plugin_api).
add_library(rgbdbench_plugin_api INTERFACE)
add_library(rgbdbench::plugin_api ALIAS rgbdbench_plugin_api)
target_include_directories(rgbdbench_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/plugin/include>
  $<INSTALL_INTERFACE:include>)

add_subdirectory(report)

