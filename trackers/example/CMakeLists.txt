# The example plugin (librgbdbench_example.so). This file works in two ways:
#  - in the rgbdbench tree, where trackers/CMakeLists.txt adds it and the plugin lands in
#    build/plugins/;
#  - on its own, against an installed rgbdbench (copy this folder to start your own plugin):
#      cmake -S . -B build -DCMAKE_PREFIX_PATH=<rgbdbench install prefix>
#      cmake --build build          # -> build/plugins/librgbdbench_example.so
#    Set RGBDBENCH_PLUGIN_OUTPUT_DIR to put the plugin elsewhere.
cmake_minimum_required(VERSION 3.22)
project(rgbdbench_example_plugin VERSION 1.0.0 LANGUAGES CXX)

if(NOT TARGET rgbdbench::plugin_api)
  # Gives the target rgbdbench::plugin_api (the ABI headers) and rgbdbench_add_plugin().
  find_package(rgbdbench 0.1 REQUIRED)
endif()
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)

# A MODULE library that exports only rgbdbench_plugin_entry.
rgbdbench_add_plugin(rgbdbench_example SOURCES
  ExamplePlugin.cpp
  TemplateMatcher.cpp)
target_compile_features(rgbdbench_example PRIVATE cxx_std_17)
target_link_libraries(rgbdbench_example PRIVATE opencv_core opencv_imgproc)
