#include <gtest/gtest.h>

#include <cmath>

#include "harness/common/Error.h"
#include "harness/results/JobResult.h"
#include "harness/results/RunManifest.h"

namespace rgbdbench::harness {
namespace {

using nlohmann::json;

JobResult SmallJob() {
    JobResult job;
    job.job_key = "k";
    job.variant = "TM";
    job.plugin = "example";
    job.parameters = {{"search_radius_px", 20}};
    job.sequence = "alpha";
    job.ok = true;
    job.boxes = {metrics::Box{1, 2, 3, 4}, std::nullopt};
    job.confidence = {1.0, 0.25};
    job.time_s = {0.01, 0.002};
    job.diagnostics["peak"] = {std::nan(""), 0.5};
    return job;
}

TEST(JobResultJson, RoundTripsIncludingAbsentBoxesAndNanDiagnostics) {
    const JobResult back = JobResultFromJson(ToJson(SmallJob()), "job.json");
    ASSERT_EQ(back.FrameCount(), 2);
    EXPECT_DOUBLE_EQ(back.boxes[0]->h, 4);
    EXPECT_FALSE(back.boxes[1].has_value());
    EXPECT_DOUBLE_EQ(back.confidence[1], 0.25);
    EXPECT_TRUE(std::isnan(back.diagnostics.at("peak")[0]));  // stored as null
    EXPECT_DOUBLE_EQ(back.diagnostics.at("peak")[1], 0.5);
    EXPECT_EQ(back.parameters.at("search_radius_px"), 20);
    EXPECT_DOUBLE_EQ(back.UpdateTimeSeconds(), 0.002);
}

TEST(JobResultJson, MalformedDocumentsAreErrorsNamingTheFile) {
    json doc = ToJson(SmallJob());
    doc["format_version"] = 1e30;  // found by FuzzResultJson: was undefined behaviour
    EXPECT_THROW(JobResultFromJson(doc, "job.json"), Error);
    doc = ToJson(SmallJob());
    doc["frames"]["confidence"] = json::array({1});
    try {
        JobResultFromJson(doc, "job.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("job.json: frames.confidence: expected an array of 2"),
                  std::string::npos)
            << e.what();
    }
    doc = ToJson(SmallJob());
    doc["frames"]["box"][0] = json::array({1, 2, 3});
    EXPECT_THROW(JobResultFromJson(doc, "job.json"), Error);
    doc.erase("variant");
    EXPECT_THROW(JobResultFromJson(doc, "job.json"), Error);
}

TEST(RunManifestJson, RoundTripAndCheckedIntegers) {
    RunManifest manifest;
    manifest.experiment = "e";
    manifest.profiles = {"ptb"};
    manifest.sequences.push_back({"data",
                                  "alpha",
                                  "ff",
                                  2,
                                  {metrics::Box{1, 2, 3, 4}, std::nullopt},
                                  "",
                                  "",
                                  {"rigid"},
                                  {640, 480}});
    json doc = ToJson(manifest);
    const RunManifest back = RunManifestFromJson(doc, "manifest.json");
    ASSERT_EQ(back.sequences.size(), 1u);
    EXPECT_EQ(back.sequences[0].frames, 2);
    EXPECT_FALSE(back.sequences[0].ground_truth[1].has_value());
    EXPECT_EQ(back.sequences[0].image_size.width, 640);
    EXPECT_EQ(back.sequences[0].image_size.height, 480);
    json older = doc;  // written before the image size was recorded
    older["sequences"][0].erase("image_size");
    EXPECT_FALSE(RunManifestFromJson(older, "manifest.json").sequences[0].image_size.Known());
    doc["sequences"][0]["image_size"] = json::array({640});
    EXPECT_THROW(RunManifestFromJson(doc, "manifest.json"), Error);
    doc["sequences"][0]["image_size"] = json::array({640, 480});
    doc["sequences"][0]["frames"] = 2.5;
    EXPECT_THROW(RunManifestFromJson(doc, "manifest.json"), Error);
    doc["sequences"][0]["frames"] = 1e12;
    EXPECT_THROW(RunManifestFromJson(doc, "manifest.json"), Error);
}

TEST(RunManifestJson, KeepsThePublishedTablesAndReadsOlderManifestsWithout) {
    RunManifest manifest;
    manifest.experiment = "e";
    manifest.published = {"/c/published/otr_cvpr2019.json#ptb_table1"};
    json doc = ToJson(manifest);
    EXPECT_EQ(RunManifestFromJson(doc, "manifest.json").published, manifest.published);
    doc.erase("published");  // written before the key existed
    EXPECT_TRUE(RunManifestFromJson(doc, "manifest.json").published.empty());
}

}  // namespace
}  // namespace rgbdbench::harness
