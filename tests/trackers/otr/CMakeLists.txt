# trackers/otr: properties of the CSR-DCF components (core/) and of the tracker on synthetic
# sequences. The colour-names tests read the repository's table (data/colornames/w2crs.txt).
add_executable(otr_tests
  SyntheticImages.cpp
  PatchTest.cpp
  FhogTest.cpp
  ColorNamesTest.cpp
  FftTest.cpp
  CorrelationFilterTest.cpp
  ScaleEstimatorTest.cpp
  SegmentationTest.cpp
  ModelBoxShapeTest.cpp
  LearningMaskTest.cpp
  PresenceTestTest.cpp
  FrameVerdictTest.cpp
  OccluderCueTest.cpp
  ViewSnapshotsTest.cpp
  RedetectorTest.cpp
  OtrParametersTest.cpp
  OtrTrackerTest.cpp
  OtrPluginTest.cpp)
target_link_libraries(otr_tests PRIVATE
  rgbdbench_otr_tracker GTest::gtest_main nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
target_compile_definitions(otr_tests PRIVATE
  RGBDBENCH_DATA_DIR="${RGBDBENCH_DATA_DIR}"
  RGBDBENCH_OTR_PLUGIN_PATH="$<TARGET_FILE:rgbdbench_otr>")
add_dependencies(otr_tests rgbdbench_otr)  # loaded, not linked
gtest_discover_tests(otr_tests TEST_PREFIX "trackers.otr." DISCOVERY_MODE PRE_TEST)
add_subdirectory(preimage)
