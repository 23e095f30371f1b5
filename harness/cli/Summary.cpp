#include "harness/cli/Summary.h"

#include "harness/report/EvaluationJson.h"
#include "harness/report/Report.h"

namespace rgbdbench::cli {

void PrintTables(const harness::ExperimentEvaluation& evaluation, std::ostream& out) {
    harness::PrintReport(evaluation, out);
}

void PrintJson(const harness::ExperimentEvaluation& evaluation, std::ostream& out) {
    nlohmann::json document;
    if (evaluation.profiles.size() == 1) {
        document = harness::ProfileToJson(evaluation.profiles.front());
    } else {
        document = nlohmann::json::array();
        for (const auto& profile : evaluation.profiles)
            document.push_back(harness::ProfileToJson(profile));
    }
    out << document.dump(2) << "\n";
}

}  // namespace rgbdbench::cli
