# Tests of the harness: box files, dataset loaders, frame decoding, configs, the plugin loader,
# the runner end to end and the CLI's golden numbers.

# Plugins that misbehave on purpose, loaded by the tests (not installed, not in build/plugins).
set(fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins)
foreach(fixture WrongAbiPlugin AbiV1Plugin BadSchemaPlugin NoEntryPlugin MisbehavingPlugin)
  file(GLOB fixture_source ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/${fixture}.c*)
  add_library(fixture_${fixture} MODULE ${fixture_source})
  target_link_libraries(fixture_${fixture} PRIVATE rgbdbench::plugin_api)
  set_target_properties(fixture_${fixture} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${fixture_dir}
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden)
endforeach()

add_executable(harness_tests
  TestData.cpp
  BoxFileTest.cpp
  DatasetTest.cpp
  FrameLoaderTest.cpp
  ConfigTest.cpp
  PluginLoaderTest.cpp
  FrameSourceTest.cpp
  RunnerTest.cpp
  CliTest.cpp
  ResumeTest.cpp
  IsolateTest.cpp
  ResultJsonTest.cpp
  SharedResultsFolderTest.cpp
  PublishedResultsTest.cpp
  ShippedConfigsTest.cpp
  PluginMarkdownTest.cpp
  TrackingVideoTest.cpp
  VotDatasetTest.cpp
  VotLayoutTest.cpp
  VotRegionTest.cpp
  HostileInputTest.cpp
)
target_include_directories(harness_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(harness_tests PRIVATE rgbdbench_harness GTest::gtest_main)
target_compile_definitions(harness_tests PRIVATE
  RGBDBENCH_DATA_DIR="${RGBDBENCH_DATA_DIR}"
  RGBDBENCH_SHARED_DATA_DIR="${RGBDBENCH_SHARED_DATA_DIR}"
  RGBDBENCH_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
  RGBDBENCH_PROJECT_VERSION="${PROJECT_VERSION}"
  RGBDBENCH_CLI="$<TARGET_FILE:rgbdbench>"
  RGBDBENCH_PLUGIN_DIR="${RGBDBENCH_PLUGIN_OUTPUT_DIR}"
  RGBDBENCH_WRONG_ABI_PLUGIN="$<TARGET_FILE:fixture_WrongAbiPlugin>"
  RGBDBENCH_ABI_V1_PLUGIN="$<TARGET_FILE:fixture_AbiV1Plugin>"
  RGBDBENCH_BAD_SCHEMA_PLUGIN="$<TARGET_FILE:fixture_BadSchemaPlugin>"
  RGBDBENCH_NO_ENTRY_PLUGIN="$<TARGET_FILE:fixture_NoEntryPlugin>"
  RGBDBENCH_MISBEHAVING_PLUGIN="$<TARGET_FILE:fixture_MisbehavingPlugin>")
add_dependencies(harness_tests rgbdbench rgbdbench_example rgbdbench_opencv rgbdbench_otr
  fixture_WrongAbiPlugin fixture_AbiV1Plugin fixture_BadSchemaPlugin fixture_NoEntryPlugin
  fixture_MisbehavingPlugin)
gtest_discover_tests(harness_tests TEST_PREFIX "harness." DISCOVERY_MODE PRE_TEST)

# Tests of the renderer of the embedded benchmark (harness/synth/): its own executable, so that
# the smoke suite it renders once is shared by its tests only.
add_executable(synth_tests
  TestData.cpp
  synth/SynthFixture.cpp
  synth/BriskSuiteTest.cpp
  synth/UnevenSuiteTest.cpp
  synth/KinectDepthModelTest.cpp
  synth/PlyMeshTest.cpp
  synth/RasterizerTest.cpp
  synth/RevisitSequencesTest.cpp
  synth/SuiteCacheTest.cpp
  synth/SuiteWriterTest.cpp
)
target_include_directories(synth_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/synth)
target_link_libraries(synth_tests PRIVATE rgbdbench_harness GTest::gtest_main)
target_compile_definitions(synth_tests PRIVATE
  RGBDBENCH_DATA_DIR="${RGBDBENCH_DATA_DIR}"
  RGBDBENCH_SHARED_DATA_DIR="${RGBDBENCH_SHARED_DATA_DIR}"
  RGBDBENCH_CLI="$<TARGET_FILE:rgbdbench>")
add_dependencies(synth_tests rgbdbench rgbdbench_opencv)
# The smoke suite is rendered once per ctest run (a fixture) and shared by every test process;
# run on its own, synth_tests renders it into a temporary folder.
set(synth_fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/synth_fixture)
add_test(NAME synth.RenderSmokeSuite
         COMMAND rgbdbench synth --suite smoke --force --out ${synth_fixture_dir}/smoke)
add_test(NAME synth.RenderExactSmokeSuite
         COMMAND rgbdbench synth --suite smoke --exact-depth --force --out ${synth_fixture_dir}/smoke_exact)
set_tests_properties(synth.RenderSmokeSuite synth.RenderExactSmokeSuite PROPERTIES
                     FIXTURES_SETUP synth_smoke)
gtest_discover_tests(synth_tests TEST_PREFIX "synth." DISCOVERY_MODE PRE_TEST
                     PROPERTIES FIXTURES_REQUIRED synth_smoke
                                ENVIRONMENT RGBDBENCH_SYNTH_FIXTURE=${synth_fixture_dir})
