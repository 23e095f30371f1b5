# The public plugin API: the C ABI header and the header-only C++ helper. Installed for plugin
# authors (find_package(rgbdbench) gives rgbdbench::plugin_api).
add_library(rgbdbench_plugin_api INTERFACE)
add_library(rgbdbench::plugin_api ALIAS rgbdbench_plugin_api)
target_include_directories(rgbdbench_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/plugin/include>
  $<INSTALL_INTERFACE:include>)

# Atomic file writes (temporary file + rename), shared by the report library and the rest of
# the harness: both write into folders that readers, resumed runs and other nodes look at.
add_library(rgbdbench_common STATIC common/AtomicFile.cpp)
target_include_directories(rgbdbench_common PUBLIC ${PROJECT_SOURCE_DIR})

add_subdirectory(report)

# Everything of the harness but main(): datasets, plugin loading, configs, running, results,
# evaluation. The tests link this library.
# The renderer of the embedded benchmark (synth/) needs Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(rgbdbench_harness STATIC
  common/Hash.cpp
  common/JsonFile.cpp
  dataset/BoxFile.cpp
  dataset/Dataset.cpp
  dataset/FrameLoader.cpp
  dataset/FramePrefetcher.cpp
  dataset/GroundTruth.cpp
  dataset/PtbDataset.cpp
  dataset/StcDataset.cpp
  config/ExperimentConfig.cpp
  config/JsonReader.cpp
  plugin/Plugin.cpp
  plugin/PluginRegistry.cpp
  plugin/TrackerInstance.cpp
  results/BoxJson.cpp
  results/JobKey.cpp
  results/JobResult.cpp
  results/PtbSubmission.cpp
  results/ResultStore.cpp
  results/RunManifest.cpp
  run/ChildFailure.cpp
  run/ExperimentPlan.cpp
  run/ExperimentRunner.cpp
  run/IsolatedJob.cpp
  run/JobRunner.cpp
  run/ProgressBar.cpp
  run/Variant.cpp
  eval/BoxFormatHint.cpp
  eval/EvaluateRun.cpp
  eval/PublishedResults.cpp
  synth/ContactSheet.cpp
  synth/KinectDepthModel.cpp
  synth/Mesh.cpp
  synth/PlyMesh.cpp
  synth/Primitives.cpp
  synth/Rasterizer.cpp
  synth/Suite.cpp
  synth/SuiteWriter.cpp
  synth/Texture.cpp
)
target_include_directories(rgbdbench_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(rgbdbench_harness PRIVATE RGBDBENCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(rgbdbench_harness PUBLIC
  rgbdbench_common rgbdbench_metrics rgbdbench_report rgbdbench::plugin_api
  opencv_core opencv_imgproc opencv_imgcodecs
  nlohmann_json::nlohmann_json Threads::Threads Eigen3::Eigen ${CMAKE_DL_LIBS})

# The CLI: build/rgbdbench.
add_executable(rgbdbench
  cli/main.cpp
  cli/EvalCommand.cpp
  cli/PlanCommand.cpp
  cli/PluginsCommand.cpp
  cli/ReportCommand.cpp
  cli/ReportWriter.cpp
  cli/RunCommand.cpp
  cli/RunJobCommand.cpp
  cli/ShowCommand.cpp
  cli/Summary.cpp
  cli/SynthCommand.cpp
)
target_compile_definitions(rgbdbench PRIVATE RGBDBENCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(rgbdbench PRIVATE rgbdbench_harness CLI11::CLI11)
