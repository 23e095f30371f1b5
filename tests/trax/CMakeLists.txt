# Tests of TraX both ways, written from the specification (votchallenge/trax docs/protocol.rst
# and its reference library): the protocol pieces, the client plugin against scripted
# trackers (tests/trax/trackers/, Python scripts), `rgbdbench trax-server` against scripted
# clients, and the round trip through both.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_executable(trax_tests
  ../harness/TestData.cpp
  TraxMessageTest.cpp
  TraxRegionTest.cpp
  TraxImageTest.cpp
  TraxClientTest.cpp
  TraxServerTest.cpp
  RoundTripTest.cpp)
target_include_directories(trax_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../harness)
target_link_libraries(trax_tests PRIVATE rgbdbench_harness rgbdbench_trax_client GTest::gtest_main)
target_compile_definitions(trax_tests PRIVATE
  RGBDBENCH_CLI="$<TARGET_FILE:rgbdbench>"
  RGBDBENCH_PLUGIN_DIR="${RGBDBENCH_PLUGIN_OUTPUT_DIR}"
  RGBDBENCH_TRAX_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  RGBDBENCH_SHARED_DATA_DIR="${RGBDBENCH_SHARED_DATA_DIR}")
add_dependencies(trax_tests rgbdbench rgbdbench_trax rgbdbench_example rgbdbench_opencv)
gtest_discover_tests(trax_tests TEST_PREFIX "trax." DISCOVERY_MODE PRE_TEST)
