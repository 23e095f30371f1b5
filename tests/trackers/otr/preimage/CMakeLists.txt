# trackers/otr/preimage: the 3D pre-image on views drawn exactly by the benchmark's renderer
# (harness/synth, the library rgbdbench_synth): ICP, fusion, projection, pre-processing, PLY,
# and the pre-image inside the tracker (OTR-VS).
add_executable(preimage_tests
  RenderedObject.cpp
  DepthPreprocessingTest.cpp
  ProjectiveIcpTest.cpp
  SurfelFusionTest.cpp
  LongSequenceTest.cpp
  ModelPruningTest.cpp
  PlyExportTest.cpp
  PreimageTest.cpp
  MaskBoxFitTest.cpp
  ModelProjectionTest.cpp
  OtrTrackerPreimageTest.cpp
  OtrTrackerSnapshotsTest.cpp
  OtrTrackerBoxFromModelTest.cpp
  OtrTrackerApproachTest.cpp
  OtrTrackerTurnAroundTest.cpp
  OtrTrackerNearOccluderTest.cpp)
target_include_directories(preimage_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/..)  # TrackDiagnostics.h
target_link_libraries(preimage_tests PRIVATE
  rgbdbench_otr_tracker rgbdbench_preimage rgbdbench_synth GTest::gtest_main)
gtest_discover_tests(preimage_tests TEST_PREFIX "trackers.preimage." DISCOVERY_MODE PRE_TEST)
