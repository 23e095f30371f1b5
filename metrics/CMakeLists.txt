# Pure functions over boxes and per-frame results. No OpenCV, no I/O of images.
add_library(rgbdbench_metrics STATIC
  AverageRank.cpp
  Box.cpp
  Evaluation.cpp
  LongTermScores.cpp
  MetricProfile.cpp
  Overlap.cpp
  ThresholdCurve.cpp
  VotToolkitLongTerm.cpp
  VotToolkitOverlap.cpp
)
target_include_directories(rgbdbench_metrics PUBLIC ${PROJECT_SOURCE_DIR})
