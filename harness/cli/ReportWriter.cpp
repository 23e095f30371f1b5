#include "harness/cli/ReportWriter.h"

#include <iostream>

#include "harness/cli/Summary.h"
#include "harness/common/Error.h"
#include "harness/eval/EvaluateRun.h"
#include "harness/eval/PublishedResults.h"
#include "harness/report/Report.h"
#include "harness/results/PtbSubmission.h"
#include "harness/results/ResultStore.h"

namespace rgbdbench::cli {

void AddPublishedTables(harness::ExperimentEvaluation& evaluation,
                        const std::vector<std::string>& published) {
    for (const std::string& reference : published)
        harness::AddPublishedTable(
            evaluation, harness::ReadPublishedTable(harness::ParsePublishedReference(reference)));
}

namespace {

// A report replaces index.html, report.md, tables/, plots/ and ptb_submission/ in its folder:
// only a folder that is new, empty or an earlier report (every report writes ptb_submission/
// first) may be written into.
void RefuseForeignReportFolder(const std::filesystem::path& out) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(out, ec) || fs::is_empty(out, ec)) return;
    if (fs::is_directory(out / "ptb_submission", ec) ||
        fs::is_regular_file(out / "evaluation.json", ec))
        return;
    throw harness::Error(out.string() +
                         ": is not empty and holds no earlier report (no "
                         "ptb_submission/ or evaluation.json); a report would overwrite its "
                         "files: give --out a new or empty folder");
}

}  // namespace

bool WriteRunReport(const std::filesystem::path& run_folder, const std::filesystem::path& out,
                    const std::vector<std::string>& profiles,
                    const std::vector<std::string>& published, bool print_tables,
                    std::ostream& log) {
    const harness::RunManifest manifest = harness::ResultStore(run_folder).ReadManifest();
    RefuseForeignReportFolder(out);
    const int submissions = harness::WritePtbSubmissions(run_folder, out / "ptb_submission");
    log << "PTB submission: " << submissions << " files in " << (out / "ptb_submission").string()
        << "\n";
    bool any_ground_truth = false;
    for (const auto& sequence : manifest.sequences)
        any_ground_truth = any_ground_truth || !sequence.ground_truth.empty();
    if (!any_ground_truth) {
        log << "no sequence has ground truth: no tables or plots (score the PTB evaluation set by "
               "uploading the submission to the PTB server, or give a reference ground truth)\n";
        return false;
    }
    harness::ExperimentEvaluation evaluation = harness::EvaluateRunFolder(run_folder, profiles);
    AddPublishedTables(evaluation, published.empty() ? manifest.published : published);
    harness::WriteReport(evaluation, out);
    if (print_tables) PrintTables(evaluation, std::cout);
    log << "report: " << (out / "index.html").string() << "\n";
    return true;
}

}  // namespace rgbdbench::cli
