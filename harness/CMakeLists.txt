# The harness as a stack of layers, one folder and one static library (rgbdbench_<layer>) each.
# A layer links, and may include from, only the layers it names; the build checks every include
# of every file against this list and fails on one that reaches outside it
# (cmake/RgbdbenchLayers.cmake). A layer names only layers declared above it, so this file is
# the dependency graph, bottom to top:
#
#   common    errors, atomic files, hashes, strict JSON reading
#   metrics   (../metrics) pure functions over boxes: overlap, curves, ranks, profiles
#   dataset   sequences on disk: PTB, STC and VOT layouts, box files, frame decoding
#   plugin    loading tracker plugins through the C ABI, one tracker instance
#   trax      the TraX protocol: messages, regions, images (the trax plugin and trax-server);
#             position-independent, as the plugin links it into a shared library
#   synth     the renderer of the embedded benchmark; contact sheets and tracking videos
#   results   what a job stores: boxes, timings, manifests, PTB submissions
#   eval      results against ground truth into one ExperimentEvaluation; papers' numbers
#   report    tables, plots and pages of an ExperimentEvaluation
#   config    an experiment as JSON, checked against what the layers below know
#   run       the job list, running jobs (in process or isolated), rendering suites first
#   cli       the rgbdbench command

# The public plugin API: the C ABI header and the header-only C++ helper. Installed for plugin
# authors (find_package(rgbdbench) gives rgbdbench::plugin_api).
add_library(rgbdbench_plugin_api INTERFACE)
add_library(rgbdbench::plugin_api ALIAS rgbdbench_plugin_api)
target_include_directories(rgbdbench_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/plugin/include>
  $<INSTALL_INTERFACE:include>)

rgbdbench_layer(common
  LINKS nlohmann_json::nlohmann_json)
rgbdbench_layer(dataset LAYERS common metrics
  LINKS opencv_core opencv_imgproc opencv_imgcodecs Threads::Threads)
rgbdbench_layer(plugin LAYERS common dataset metrics
  LINKS rgbdbench::plugin_api ${CMAKE_DL_LIBS})
rgbdbench_layer(trax TARGET rgbdbench_trax_protocol
  LINKS opencv_core opencv_imgproc opencv_imgcodecs)
set_target_properties(rgbdbench_trax_protocol PROPERTIES
  POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rgbdbench_layer(synth LAYERS common dataset
  LINKS Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio Threads::Threads)
rgbdbench_layer(results LAYERS common dataset metrics)
rgbdbench_layer(eval LAYERS common dataset results metrics)
rgbdbench_layer(report LAYERS common eval metrics
  LINKS opencv_core opencv_imgproc opencv_imgcodecs)
rgbdbench_layer(config LAYERS common dataset synth eval metrics)
rgbdbench_layer(run LAYERS common dataset plugin synth results config
  LINKS Threads::Threads rgbdbench_version)

# Every layer but the CLI, for the tests and tools that drive the whole harness.
add_library(rgbdbench_harness INTERFACE)
target_link_libraries(rgbdbench_harness INTERFACE
  rgbdbench_common rgbdbench_dataset rgbdbench_plugin rgbdbench_synth rgbdbench_results
  rgbdbench_eval rgbdbench_report rgbdbench_config rgbdbench_run)

# The CLI: build/rgbdbench.
rgbdbench_layer(cli EXECUTABLE TARGET rgbdbench
  LAYERS common metrics dataset plugin trax synth results eval report config run
  LINKS CLI11::CLI11 rgbdbench_version)
