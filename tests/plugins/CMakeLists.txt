# Tests of the plugins as the harness sees them: loaded with dlopen (not through the harness's
# loader, so that these tests stand on the ABI alone), driven through the C table.
add_executable(plugin_tests
  PluginLibrary.cpp
  SyntheticSequence.cpp
  PluginTableTest.cpp
  ParameterTest.cpp
  TrackingTest.cpp)
target_link_libraries(plugin_tests PRIVATE
  rgbdbench::plugin_api
  GTest::gtest_main
  nlohmann_json::nlohmann_json
  opencv_core opencv_imgproc opencv_tracking
  ${CMAKE_DL_LIBS})
target_compile_definitions(plugin_tests PRIVATE
  RGBDBENCH_OPENCV_PLUGIN_PATH="$<TARGET_FILE:rgbdbench_opencv>"
  RGBDBENCH_EXAMPLE_PLUGIN_PATH="$<TARGET_FILE:rgbdbench_example>")
# The plugins are loaded, not linked: build them with the tests.
add_dependencies(plugin_tests rgbdbench_opencv rgbdbench_example)
gtest_discover_tests(plugin_tests TEST_PREFIX "plugins." DISCOVERY_MODE PRE_TEST)

# Installs this build into a temporary prefix and builds trackers/example against it with
# find_package(rgbdbench), as a researcher would outside the tree.
add_test(NAME plugins.OutOfTreeExampleBuild
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/OutOfTreeExampleBuild.sh
          ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../../trackers/example)
set_tests_properties(plugins.OutOfTreeExampleBuild PROPERTIES TIMEOUT 600)
