// Writing a run's report folder: tables, plots and HTML when there is ground truth, and always
// the PTB submission folder. Shared by `run` (after running) and `report`.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace rgbdbench::cli {

// Returns false when nothing could be scored (no ground truth); the submission is still written.
bool WriteRunReport(const std::filesystem::path& run_folder, const std::filesystem::path& out,
                    const std::vector<std::string>& profiles, bool print_tables, std::ostream& log);

}  // namespace rgbdbench::cli
