# The layer rule of harness/CMakeLists.txt (cmake/RgbdbenchLayers.cmake) on a fixture project:
# an include across a layer boundary fails `cmake --build`.
add_test(NAME layers.IncludeAcrossALayerBoundaryFailsTheBuild
  COMMAND ${CMAKE_COMMAND}
          -DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/fixture
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fixture
          -DMODULE=${PROJECT_SOURCE_DIR}/cmake/RgbdbenchLayers.cmake
          -DGENERATOR=${CMAKE_GENERATOR}
          -DCXX=${CMAKE_CXX_COMPILER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/BuildFixture.cmake)
set_tests_properties(layers.IncludeAcrossALayerBoundaryFailsTheBuild PROPERTIES TIMEOUT 300)
