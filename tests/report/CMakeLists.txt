add_executable(test_report
  EvaluationJsonTest.cpp
  LongTermPlotsTest.cpp
  PlotRendererTest.cpp
  PlotTest.cpp
  ReportTest.cpp
  ReportersTest.cpp
  TableBuildersTest.cpp
  TableTest.cpp
)
target_link_libraries(test_report PRIVATE rgbdbench_report opencv_imgcodecs GTest::gtest_main)
gtest_discover_tests(test_report)
