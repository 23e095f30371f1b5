# libFuzzer targets for the text parsers (configure with -DRGBDBENCH_FUZZ=ON and clang; see
# scripts/fuzz.sh). Not part of the normal build or of ctest.
foreach(target FuzzBoxText FuzzFramesJson FuzzResultJson FuzzExperimentConfig)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE rgbdbench_harness)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
