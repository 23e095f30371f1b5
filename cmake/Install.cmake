# `cmake --install <build> --prefix P` installs what a plugin author and a user need:
#   P/include/rgbdbench/{plugin_abi.h,plugin.hpp}  the plugin ABI and its C++ helper
#   P/lib/cmake/rgbdbench/                          find_package(rgbdbench): the INTERFACE target
#                                                   rgbdbench::plugin_api, rgbdbench_add_plugin()
#   P/bin/rgbdbench                                 the CLI (when it is built)
#   P/lib/rgbdbench/plugins/                        the plugins built in this tree
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RGBDBENCH_ROOT_DIR ${CMAKE_CURRENT_LIST_DIR}/..)

set(RGBDBENCH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rgbdbench)
set(RGBDBENCH_INSTALL_PLUGINDIR ${CMAKE_INSTALL_LIBDIR}/rgbdbench/plugins)

# The headers and the target that carries their include directory (its INSTALL_INTERFACE is
# set in harness/CMakeLists.txt). Exported as rgbdbench::plugin_api, the name used in-tree.
install(FILES
  ${RGBDBENCH_ROOT_DIR}/harness/plugin/include/rgbdbench/plugin_abi.h
  ${RGBDBENCH_ROOT_DIR}/harness/plugin/include/rgbdbench/plugin.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rgbdbench)
set_target_properties(rgbdbench_plugin_api PROPERTIES EXPORT_NAME plugin_api)
install(TARGETS rgbdbench_plugin_api EXPORT rgbdbenchTargets)
install(EXPORT rgbdbenchTargets
  NAMESPACE rgbdbench::
  DESTINATION ${RGBDBENCH_INSTALL_CMAKEDIR})

# The package: the config (which sets a default plugin output directory and then includes the
# same RgbdbenchPlugin.cmake the tree uses), its version file and the helper itself.
configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/rgbdbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rgbdbenchConfig.cmake
  INSTALL_DESTINATION ${RGBDBENCH_INSTALL_CMAKEDIR}
  PATH_VARS RGBDBENCH_INSTALL_PLUGINDIR CMAKE_INSTALL_INCLUDEDIR)
# The package is headers and CMake code only; the plugin ABI version (RGBDBENCH_ABI_VERSION),
# checked when a plugin is loaded, is what guards binary compatibility.
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/rgbdbenchConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMajorVersion
  ARCH_INDEPENDENT)
install(FILES
  ${PROJECT_BINARY_DIR}/rgbdbenchConfig.cmake
  ${PROJECT_BINARY_DIR}/rgbdbenchConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/RgbdbenchPlugin.cmake
  DESTINATION ${RGBDBENCH_INSTALL_CMAKEDIR})

# The CLI and the plugins, when this tree builds them.
if(TARGET rgbdbench)
  install(TARGETS rgbdbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
get_property(rgbdbench_plugin_targets GLOBAL PROPERTY RGBDBENCH_PLUGIN_TARGETS)
foreach(plugin IN LISTS rgbdbench_plugin_targets)
  install(TARGETS ${plugin} LIBRARY DESTINATION ${RGBDBENCH_INSTALL_PLUGINDIR})
endforeach()
