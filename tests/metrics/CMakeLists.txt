add_executable(test_metrics
  AverageRankTest.cpp
  EvaluationTest.cpp
  LongTermScoresTest.cpp
  MetricProfileTest.cpp
  OverlapTest.cpp
  StcGoldenTest.cpp
  ThresholdCurveTest.cpp
  VotToolkitLongTermTest.cpp
  VotToolkitOverlapTest.cpp
)
target_link_libraries(test_metrics PRIVATE rgbdbench_metrics GTest::gmock GTest::gtest_main)
target_compile_definitions(test_metrics PRIVATE
  RGBDBENCH_DATA_DIR="${RGBDBENCH_DATA_DIR}")
gtest_discover_tests(test_metrics)
