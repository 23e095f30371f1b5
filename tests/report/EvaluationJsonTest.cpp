#include <gtest/gtest.h>

#include <set>

#include "TestEvaluations.h"
#include "harness/report/EvaluationJson.h"

namespace rgbdbench::harness {
namespace {

std::set<std::string> Keys(const nlohmann::json& object) {
    std::set<std::string> keys;
    for (const auto& item : object.items()) keys.insert(item.key());
    return keys;
}

TEST(EvaluationJson, ProfileShapeForEvalJson) {
    const ExperimentEvaluation experiment = report_test::SmallExperiment();
    const nlohmann::json json = ProfileToJson(experiment.profiles[0]);
    EXPECT_EQ(Keys(json), (std::set<std::string>{"profile", "trackers"}));
    EXPECT_EQ(json["profile"], "ptb");
    EXPECT_EQ(Keys(json["trackers"]), (std::set<std::string>{"otr_1", "csr&co", "broken"}));
    const nlohmann::json& otr = json["trackers"]["otr_1"];
    EXPECT_EQ(Keys(otr),
              (std::set<std::string>{"auc", "precision20", "success50", "average_overlap", "fps",
                                     "per_category", "failed_jobs", "published"}));
    EXPECT_DOUBLE_EQ(otr["auc"].get<double>(), 0.6);
    EXPECT_DOUBLE_EQ(otr["precision20"].get<double>(), 0.9);
    EXPECT_DOUBLE_EQ(otr["success50"].get<double>(), 0.8);
    EXPECT_DOUBLE_EQ(otr["average_overlap"].get<double>(), 0.8 - 0.1);
    EXPECT_DOUBLE_EQ(otr["fps"].get<double>(), 25.0);
    EXPECT_EQ(otr["failed_jobs"], 0);
    EXPECT_EQ(otr["published"], false);
    EXPECT_EQ(Keys(otr["per_category"]), (std::set<std::string>{"human", "rigid"}));
    EXPECT_EQ(Keys(otr["per_category"]["human"]),
              (std::set<std::string>{"auc", "precision20", "success50", "average_overlap"}));
    EXPECT_DOUBLE_EQ(otr["per_category"]["rigid"]["success50"].get<double>(), 0.5);
}

TEST(EvaluationJson, FailedVariantIsNullNotZero) {
    const ExperimentEvaluation experiment = report_test::SmallExperiment();
    const nlohmann::json broken = ProfileToJson(experiment.profiles[0])["trackers"]["broken"];
    for (const char* key : {"auc", "precision20", "success50", "average_overlap", "fps"}) {
        EXPECT_TRUE(broken[key].is_null()) << key;
    }
    EXPECT_EQ(broken["failed_jobs"], 2);
}

TEST(EvaluationJson, PerDatasetScoresOnlyWithDatasetsAndFailedJobsCounted) {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    VariantEvaluation& otr = experiment.profiles[0].variants[0];
    otr.per_dataset["s1"] = report_test::TestScores(0.75, 0.6, 0.9);
    otr.failed_per_dataset["s2"] = 1;
    const nlohmann::json trackers = ProfileToJson(experiment.profiles[0])["trackers"];
    EXPECT_FALSE(trackers["csr&co"].contains("per_dataset"));
    const nlohmann::json& per_dataset = trackers["otr_1"]["per_dataset"];
    EXPECT_EQ(Keys(per_dataset), (std::set<std::string>{"s1", "s2"}));
    EXPECT_DOUBLE_EQ(per_dataset["s1"]["success50"].get<double>(), 0.75);
    EXPECT_EQ(per_dataset["s1"]["failed_jobs"], 0);
    EXPECT_EQ(per_dataset["s2"], (nlohmann::json{{"failed_jobs", 1}}));
}

TEST(EvaluationJson, ExperimentListsEveryProfile) {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    experiment.profiles.push_back(experiment.profiles[0]);
    experiment.profiles[1].profile.name = "stc";
    const nlohmann::json json = ExperimentToJson(experiment);
    EXPECT_EQ(json["schema_version"], 1);
    EXPECT_EQ(json["experiment"], "small");
    ASSERT_EQ(json["profiles"].size(), 2u);
    EXPECT_EQ(json["profiles"][1]["profile"], "stc");
    EXPECT_EQ(json["profiles"][0], ProfileToJson(experiment.profiles[0]));
}

TEST(EvaluationJson, DuplicateVariantNamesAreRejected) {
    ExperimentEvaluation experiment = report_test::SmallExperiment();
    experiment.profiles[0].variants[1].variant = "otr_1";
    EXPECT_THROW(ProfileToJson(experiment.profiles[0]), std::invalid_argument);
}

}  // namespace
}  // namespace rgbdbench::harness
