#include "harness/cli/Summary.h"

#include "harness/report/ConsoleReporter.h"
#include "harness/report/EvaluationJson.h"
#include "harness/report/TableBuilders.h"

namespace rgbdbench::cli {

void PrintTables(const harness::ExperimentEvaluation& evaluation, std::ostream& out) {
    const harness::ConsoleReporter console;
    for (const auto& profile : evaluation.profiles) {
        out << console.Render(harness::BuildOverallTable(evaluation, profile)) << "\n";
        if (auto table = harness::BuildCategoryRankTable(evaluation, profile,
                                                         harness::PrimaryScore(profile.profile)))
            out << console.Render(*table) << "\n";
    }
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
