# Tables, reporters (Markdown, CSV, LaTeX, console, JSON, HTML), plots (SVG, PNG) and the report
# entry point. Uses the metrics' structs and its ranking (metrics/AverageRank.h).
add_library(rgbdbench_report STATIC
  ConsoleReporter.cpp
  CsvReporter.cpp
  EvaluationJson.cpp
  HtmlPage.cpp
  HtmlReporter.cpp
  JsonReporter.cpp
  LatexReporter.cpp
  LongTermPlots.cpp
  MarkdownReporter.cpp
  MarkupEscape.cpp
  Plot.cpp
  PlotRenderer.cpp
  PngCanvas.cpp
  Report.cpp
  ReportedScore.cpp
  SvgCanvas.cpp
  Table.cpp
  TableBuilders.cpp
  TableReporter.cpp
)
# Includes are rooted at the repository: "harness/report/Table.h", "metrics/Evaluation.h".
target_include_directories(rgbdbench_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rgbdbench_report
  PUBLIC rgbdbench_metrics nlohmann_json::nlohmann_json opencv_core
  PRIVATE rgbdbench_common
  PRIVATE opencv_imgproc opencv_imgcodecs)
