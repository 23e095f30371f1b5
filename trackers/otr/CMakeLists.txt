# The "otr" plugin (build/plugins/librgbdbench_otr.so) and the libraries it is made of:
#   rgbdbench_dcf  (core/) reusable CSR-DCF components: fHOG, colour names (with the table
#                  of data/colornames/ compiled in), features, ADMM
#                  filter learning, DSST scale, colour+depth segmentation, presence test, occluder cue,
#                  view-specific snapshots and re-detection;
#   rgbdbench_preimage (preimage/) the 3D pre-image: surfel model of the target, depth
#                  pre-processing, projective ICP, fusion, pruning (the model's bound),
#                  projection to a mask, PLY export;
#   rgbdbench_otr_tracker  the tracker and its parameters (tests link it directly).
# The colour-names table is compiled in: a build step reads data/colornames/w2crs.txt with the
# same reader as color_names_path (core/ColorNames.cpp) and writes it out as a C++ array.
add_executable(embed_color_names EmbedColorNames.cpp core/ColorNames.cpp)
target_include_directories(embed_color_names PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(embed_color_names PRIVATE opencv_core)
set_target_properties(embed_color_names PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(color_names_table ${RGBDBENCH_DATA_DIR}/colornames/w2crs.txt)
set(color_names_source ${CMAKE_CURRENT_BINARY_DIR}/generated/EmbeddedColorNamesData.cpp)
add_custom_command(OUTPUT ${color_names_source}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND embed_color_names ${color_names_table} ${color_names_source}
  DEPENDS embed_color_names ${color_names_table}
  COMMENT "Embedding the colour-names table data/colornames/w2crs.txt"
  VERBATIM)

add_library(rgbdbench_dcf STATIC
  core/Fhog.cpp
  core/ColorNames.cpp
  core/EmbeddedColorNames.cpp
  ${color_names_source}
  core/Features.cpp
  core/Patch.cpp
  core/Fft.cpp
  core/CorrelationFilter.cpp
  core/ScaleEstimator.cpp
  core/Segmentation.cpp
  core/LearningMask.cpp
  core/PresenceTest.cpp
  core/OccluderCue.cpp
  core/ViewSnapshots.cpp
  core/Redetector.cpp)
target_include_directories(rgbdbench_dcf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# FFTW 3 in single precision (libfftw3-dev, scripts/setup.sh): the filters' transforms (core/Fft.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F REQUIRED IMPORTED_TARGET fftw3f)
target_link_libraries(rgbdbench_dcf PUBLIC opencv_core opencv_imgproc PRIVATE PkgConfig::FFTW3F)
set_target_properties(rgbdbench_dcf PROPERTIES CXX_VISIBILITY_PRESET hidden
                                               VISIBILITY_INLINES_HIDDEN ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(rgbdbench_preimage STATIC
  preimage/SurfelModel.cpp
  preimage/DepthPreprocessing.cpp
  preimage/ModelRendering.cpp
  preimage/ProjectiveIcp.cpp
  preimage/SurfelFusion.cpp
  preimage/ModelPruning.cpp
  preimage/MaskBoxFit.cpp
  preimage/ModelProjection.cpp
  preimage/Preimage.cpp
  preimage/PlyExport.cpp
  preimage/PclBackends.cpp)
target_include_directories(rgbdbench_preimage PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rgbdbench_preimage PUBLIC opencv_core opencv_imgproc Eigen3::Eigen)
# PCL's registration and organised normals (libpcl-dev, scripts/setup.sh); only PclBackends.cpp
# includes PCL's headers (they cost compile time). pcl_features' CMake interface lists ~30 VTK
# libraries that libpcl_features.so itself does not need: link PCL's library files directly, so
# that the plugin does not load VTK.
find_package(PCL 1.10 REQUIRED COMPONENTS common kdtree octree search sample_consensus filters
                                          features registration)
set(rgbdbench_pcl_includes ${PCL_INCLUDE_DIRS})
list(FILTER rgbdbench_pcl_includes EXCLUDE REGEX "^/usr/include/?$")
target_include_directories(rgbdbench_preimage SYSTEM PRIVATE ${rgbdbench_pcl_includes})
foreach(component registration features filters sample_consensus search octree kdtree common)
  target_link_libraries(rgbdbench_preimage PRIVATE $<TARGET_FILE:pcl_${component}>)
endforeach()
# GCC 12 reports -Warray-bounds inside Eigen's SSE loads as PCL instantiates Eigen::umeyama (a
# known false positive of that compiler in Eigen 3.4); only this file instantiates it.
set_source_files_properties(preimage/PclBackends.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
set_target_properties(rgbdbench_preimage PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                    VISIBILITY_INLINES_HIDDEN ON)

add_library(rgbdbench_otr_tracker STATIC FrameVerdict.cpp ModelBoxShape.cpp OtrParameters.cpp
                                          OtrTracker.cpp)
target_include_directories(rgbdbench_otr_tracker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rgbdbench_otr_tracker PUBLIC rgbdbench_dcf rgbdbench_preimage
                                                   rgbdbench_tracker_common)
set_target_properties(rgbdbench_otr_tracker PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                       VISIBILITY_INLINES_HIDDEN ON)

rgbdbench_add_plugin(rgbdbench_otr SOURCES OtrPlugin.cpp)
target_link_libraries(rgbdbench_otr PRIVATE rgbdbench_otr_tracker)
