# Tests of TraX both ways, written from the specification (votchallenge/trax docs/protocol.rst
# and its reference library): the protocol pieces, the client plugin against scripted
# trackers, `rgbdbench trax-server` against scripted clients, the round trip through both, the
# pure-Python module, and a Python tracker beside C++ plugins on the smoke suite.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# The interpreter itself, not a launcher (a pyenv shim takes seconds to start on a busy machine,
# which the timeout tests would read as a hang).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(sys.executable)"
                OUTPUT_VARIABLE trax_test_python OUTPUT_STRIP_TRAILING_WHITESPACE)

add_executable(trax_tests
  ../harness/TestData.cpp
  TraxMessageTest.cpp
  TraxRegionTest.cpp
  TraxImageTest.cpp
  TraxClientTest.cpp
  TrackerProcessTest.cpp
  TraxServerTest.cpp
  RoundTripTest.cpp)
target_include_directories(trax_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../harness)
target_link_libraries(trax_tests PRIVATE rgbdbench_harness rgbdbench_trax_client GTest::gtest_main)
target_compile_definitions(trax_tests PRIVATE
  RGBDBENCH_CLI="$<TARGET_FILE:rgbdbench>"
  RGBDBENCH_PLUGIN_DIR="${RGBDBENCH_PLUGIN_OUTPUT_DIR}"
  RGBDBENCH_TRAX_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  RGBDBENCH_TEST_PYTHON="${trax_test_python}"
  RGBDBENCH_DATA_DIR="${RGBDBENCH_DATA_DIR}"
  RGBDBENCH_SHARED_DATA_DIR="${RGBDBENCH_SHARED_DATA_DIR}")
add_dependencies(trax_tests rgbdbench rgbdbench_trax rgbdbench_example rgbdbench_opencv)
gtest_discover_tests(trax_tests TEST_PREFIX "trax." DISCOVERY_MODE PRE_TEST)

add_test(NAME trax.PythonModule
  COMMAND ${Python3_EXECUTABLE} -m unittest -v test_rgbdbench_trax
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

# The example Python tracker (python/examples/ncc_tracker.py, needs python3-opencv) beside the
# C++ plugins in one sweep on the smoke suite, in process with -j 2 and with --isolate.
add_test(NAME trax.PythonTrackerOnSmokeSuite
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/PythonTrackerOnSmokeSuite.sh
          $<TARGET_FILE:rgbdbench> ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tests/harness/synth_fixture/smoke)
set_tests_properties(trax.PythonTrackerOnSmokeSuite PROPERTIES FIXTURES_REQUIRED synth_smoke TIMEOUT 900)
