# The "opencv" plugin: OpenCV contrib's CSRT, KCF and MOSSE trackers
# (build/plugins/librgbdbench_opencv.so).
rgbdbench_add_plugin(rgbdbench_opencv SOURCES
  OpenCvPlugin.cpp
  OpenCvTracker.cpp
  CsrtTracker.cpp
  KcfTracker.cpp
  MosseTracker.cpp)
target_link_libraries(rgbdbench_opencv PRIVATE
  opencv_core opencv_imgproc opencv_tracking nlohmann_json::nlohmann_json
  rgbdbench_tracker_common)
