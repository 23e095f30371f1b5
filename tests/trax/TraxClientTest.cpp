// The "trax" plugin (rgbdbench's TraX client) against scripted trackers (trackers/
// scripted_tracker.py): what it sends, what it reads back, and that every way a tracker can
// fail ends its job with the reason and the tail of its stderr, never the run.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/results/ResultStore.h"
#include "harness/run/ExperimentRunner.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;
using testing::SyntheticSequenceSpec;
using testing::TemporaryFolder;

const std::string kScript = std::string(RGBDBENCH_TRAX_TEST_DIR) + "/trackers/scripted_tracker.py";
const std::string kPython = RGBDBENCH_TEST_PYTHON;

std::string Scripted(const std::string& name, const std::string& mode, int frame = -1,
                     const std::string& extra = "") {
    std::string command = R"([")" + kPython + R"(", ")" + kScript + R"(", ")" + mode + "\"";
    if (frame >= 0) command += ", \"" + std::to_string(frame) + "\"";
    command += "]";
    return R"({"name": ")" + name +
           R"(", "plugin": "trax", "type": "trax", "parameters": {"command": )" + command + extra +
           "}}";
}

class TraxClientTest : public ::testing::Test {
protected:
    void SetUp() override {
        spec_.frames = 8;
        testing::WritePtbSequence(dir_.Path() / "data", spec_);
    }

    RunSummary Run(const std::string& trackers, int jobs = 1) {
        testing::WriteText(
            dir_.Path() / "exp.json",
            R"({"name": "e", "output": "out", "jobs": )" + std::to_string(jobs) +
                R"(, "profiles": ["ptb"], "datasets": [{"path": "data"}], "trackers": [)" +
                trackers + "]}");
        std::ostringstream log;
        RunOptions options;
        options.force = true;
        return RunExperiment(ReadExperimentConfig(dir_.Path() / "exp.json"), registry_, options,
                             log);
    }

    JobResult Result(const std::string& variant) {
        const ResultStore store(dir_.Path() / "out");
        std::optional<JobResult> result = store.ReadJob(store.JobPath(variant, "data", spec_.name));
        if (!result) throw std::runtime_error("no result for " + variant);
        return *result;
    }

    // The error of a job that must have failed.
    std::string Failure(const std::string& variant) {
        const JobResult result = Result(variant);
        EXPECT_FALSE(result.ok) << variant;
        return result.error;
    }

    SyntheticSequenceSpec spec_;
    TemporaryFolder dir_{"trax-client"};
    PluginRegistry registry_{{RGBDBENCH_PLUGIN_DIR}};
};

TEST_F(TraxClientTest, AWellBehavedTrackerIsRunAndItsPropertiesKept) {
    ASSERT_EQ(Run(Scripted("ok", "ok")).jobs_failed, 0);
    const JobResult r = Result("ok");
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.boxes.size(), static_cast<size_t>(spec_.frames));
    double init[4];
    testing::SquareBox(spec_, 0, init);
    for (size_t i = 1; i < r.boxes.size(); ++i) {
        ASSERT_TRUE(r.boxes[i]) << i;
        // The initial box crossed the protocol both ways unchanged.
        EXPECT_EQ(r.boxes[i]->x, init[0]);
        EXPECT_EQ(r.boxes[i]->w, init[2]);
        EXPECT_EQ(r.confidence[i], 0.5);
        // score=<frame> became a diagnostic (frame i is the tracker's frame i + 1).
        EXPECT_EQ(r.diagnostics.at("score")[i], static_cast<double>(i + 1));
    }
}

TEST_F(TraxClientTest, AnEmptyRegionMeansAbsent) {
    ASSERT_EQ(
        Run(Scripted("absent", "absent", 4) + "," + Scripted("empty", "empty", 5)).jobs_failed, 0);
    const JobResult absent = Result("absent"), empty = Result("empty");
    EXPECT_FALSE(absent.boxes[3]);
    EXPECT_EQ(absent.confidence[3], 0.25);
    EXPECT_TRUE(absent.boxes[2]);
    EXPECT_FALSE(empty.boxes[4]);
    EXPECT_EQ(empty.confidence[4], 0.0) << "absent without a confidence: 0";
}

TEST_F(TraxClientTest, PolygonMaskAndVersion1TrackersAreServedInTheirFormats) {
    ASSERT_EQ(Run(Scripted("polygon", "polygon") + "," + Scripted("mask", "mask") + "," +
                  Scripted("v1", "v1"))
                  .jobs_failed,
              0);
    double init[4];
    testing::SquareBox(spec_, 0, init);
    // The polygon of the box's corners comes back as the box; the mask as its pixels.
    EXPECT_EQ(Result("polygon").boxes[3]->x, init[0]);
    EXPECT_EQ(Result("polygon").boxes[3]->h, init[3]);
    EXPECT_EQ(Result("mask").boxes[3]->w, init[2]);  // whole-pixel boxes stay whole
    EXPECT_EQ(Result("v1").boxes[7]->y, init[1]);
}

TEST_F(TraxClientTest, ImagesAreSentAsFilesWherePossibleElseAsPixels) {
    // PTB corrected_depth holds plain millimetres: both channels go as paths.
    const fs::path record = dir_.Path() / "record.txt";
    const std::string env = R"(, "environment": {"RECORD": ")" + record.string() + R"("})";
    ASSERT_EQ(Run(Scripted("auto", "record", -1, env)).jobs_failed, 0);
    std::ifstream in(record);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, "1 color:path depth:path");

    // Raw PTB depth is bit-rotated: never sent as its file.
    SyntheticSequenceSpec raw = spec_;
    raw.raw_ptb_depth = true;
    fs::remove_all(dir_.Path() / "data");
    testing::WritePtbSequence(dir_.Path() / "data", raw);
    fs::remove(record);
    ASSERT_EQ(Run(Scripted("auto", "record", -1, env)).jobs_failed, 0);
    std::ifstream raw_in(record);
    std::getline(raw_in, first);
    EXPECT_EQ(first, "1 color:path depth:image");

    // STC layout (plain millimetres too): paths again.
    fs::remove_all(dir_.Path() / "data");
    testing::WriteStcSequence(dir_.Path() / "data", spec_);
    fs::remove(record);
    ASSERT_EQ(Run(Scripted("auto", "record", -1, env)).jobs_failed, 0);
    std::ifstream stc_in(record);
    std::getline(stc_in, first);
    EXPECT_EQ(first, "1 color:path depth:path");
    fs::remove_all(dir_.Path() / "data");
    testing::WritePtbSequence(dir_.Path() / "data", raw);

    // Forced formats, and a tracker that takes only buffers.
    fs::remove(record);
    ASSERT_EQ(
        Run(R"({"name": "memory", "plugin": "trax", "type": "trax", "parameters": {"command": [")" +
            kPython + R"(", ")" + kScript + R"(", "record"], "image_format": "memory")" + env +
            "}}")
            .jobs_failed,
        0);
    std::ifstream memory_in(record);
    std::getline(memory_in, first);
    EXPECT_EQ(first, "1 color:image depth:image");
    fs::remove(record);
    ASSERT_EQ(
        Run(R"({"name": "buffer", "plugin": "trax", "type": "trax", "parameters": {"command": [")" +
            kPython + R"(", ")" + kScript + R"(", "record", "buffer"])" + env + "}}")
            .jobs_failed,
        0);
    std::ifstream buffer_in(record);
    std::getline(buffer_in, first);
    EXPECT_EQ(first, "1 color:data depth:data");
    // "path" insisted on with bit-rotated depth is refused, saying why.
    Run(R"({"name": "path", "plugin": "trax", "type": "trax", "parameters": {"command": [")" +
        kPython + R"(", ")" + kScript + R"(", "ok"], "image_format": "path"}})");
    EXPECT_NE(Failure("path").find("image_format is \"path\" but the depth image has no file"),
              std::string::npos)
        << Failure("path");
}

TEST_F(TraxClientTest, ACrashFailsTheJobWithTheExitStatusAndTheTailOfStderr) {
    const RunSummary summary = Run(Scripted("crash", "crash", 4) + "," +
                                   Scripted("segv", "segfault", 3) + "," + Scripted("ok", "ok"));
    EXPECT_EQ(summary.jobs_failed, 2);
    EXPECT_TRUE(Result("ok").ok);
    const std::string crash = Failure("crash");
    EXPECT_NE(crash.find("failed at frame 4: exited with status 3"), std::string::npos) << crash;
    EXPECT_NE(crash.find("scripted_tracker: crashing at frame 4"), std::string::npos) << crash;
    const std::string segv = Failure("segv");
    EXPECT_NE(segv.find("was killed by signal 11 (Segmentation fault)"), std::string::npos) << segv;
    EXPECT_NE(segv.find("segfault at frame 3"), std::string::npos) << segv;
}

TEST_F(TraxClientTest, AHangPastTimeoutFailsTheJob) {
    // timeout_s bounds each frame after the first; the start-up has its own, longer allowance.
    Run(Scripted("hang", "hang", 3, R"(, "timeout_s": 2)") + "," +
        Scripted("silent", "silent", -1, R"(, "startup_timeout_s": 2)"));
    const std::string silent = Failure("silent");
    EXPECT_NE(
        silent.find("did not start a TraX session: did not send its hello within the time limit"),
        std::string::npos)
        << silent;
    EXPECT_NE(silent.find("loading a very large model"), std::string::npos) << silent;
    const std::string hang = Failure("hang");
    EXPECT_NE(
        hang.find("failed at frame 3: did not send its state for frame 3 within the time limit"),
        std::string::npos)
        << hang;
    EXPECT_NE(hang.find("hanging at frame 3"), std::string::npos) << hang;
}

TEST_F(TraxClientTest, ProtocolBreaksFailTheJobNamingTheBreak) {
    Run(Scripted("garbage", "garbage", 3) + "," + Scripted("unknown", "unknown", 2) + "," +
        Scripted("two", "two_regions", 2) + "," + Scripted("quit", "quit", 5) + "," +
        Scripted("hello_args", "hello_args") + "," + Scripted("bad_format", "bad_format") + "," +
        Scripted("ir", "ir") + "," + Scripted("no_hello", "no_hello"));
    EXPECT_NE(Failure("garbage").find(
                  "failed at frame 3: protocol error: malformed TraX state message: a quoted "
                  "argument is not closed"),
              std::string::npos)
        << Failure("garbage");
    EXPECT_NE(Failure("unknown").find("protocol error: unknown TraX message 'statusreport'"),
              std::string::npos)
        << Failure("unknown");
    EXPECT_NE(
        Failure("two").find(
            "its reply to frame 2: a state message has one argument (the region), this one has 2"),
        std::string::npos)
        << Failure("two");
    EXPECT_NE(Failure("quit").find("protocol error: it quit at frame 5: giving up"),
              std::string::npos)
        << Failure("quit");
    EXPECT_NE(Failure("hello_args")
                  .find("did not start a TraX session: protocol error: a hello message has no "
                        "arguments, this one has 1"),
              std::string::npos)
        << Failure("hello_args");
    EXPECT_NE(Failure("bad_format").find("unknown image format 'jpeg' in trax.image"),
              std::string::npos)
        << Failure("bad_format");
    EXPECT_NE(Failure("ir").find("asks for the ir channel"), std::string::npos) << Failure("ir");
    const std::string no_hello = Failure("no_hello");
    EXPECT_NE(no_hello.find(
                  "did not start a TraX session: exited with status 5 before sending its hello"),
              std::string::npos)
        << no_hello;
    EXPECT_NE(no_hello.find("no hello today"), std::string::npos) << no_hello;
}

// A message no request asked for would put every later reply one frame late, each box
// scored against the wrong frame. Already waiting when the next request is due, it ends the
// session there, naming it; a quit of its own is reported as one.
TEST_F(TraxClientTest, AMessageNoRequestAskedForFailsTheJobBeforeTheRepliesGetOutOfStep) {
    Run(Scripted("twice", "twice", 3) + "," + Scripted("quit", "quit_unasked", 4));
    const std::string twice = Failure("twice");
    EXPECT_NE(twice.find("failed at frame 4: protocol error: it sent '@@TRAX:state \""),
              std::string::npos)
        << twice;
    EXPECT_NE(twice.find("' before frame 4 was sent; a tracker sends one reply per frame"),
              std::string::npos)
        << twice;
    EXPECT_NE(Failure("quit").find("failed at frame 5: protocol error: it quit before frame 5: "
                                   "out of memory"),
              std::string::npos)
        << Failure("quit");
}

// The tail in the message is the one read after the tracker was stopped, when that holds
// more than the one read at the break, not only when it is longer: with the tail at its size
// limit, what it wrote while going down replaces older lines of the same length.
TEST_F(TraxClientTest, WhatATrackerWritesWhileGoingDownIsInTheMessageWhenTheTailIsFull) {
    Run(Scripted("words", "garbage_then_last_words", 3));
    const std::string words = Failure("words");
    EXPECT_NE(words.find("protocol error: malformed TraX state message"), std::string::npos)
        << words;
    EXPECT_NE(words.find("scripted_tracker: last words after the break"), std::string::npos)
        << words;
    EXPECT_NE(words.find("scripted_tracker: line 39"), std::string::npos) << words;
}

TEST_F(TraxClientTest, AFloodOfStderrOrChatterOnStdoutDoesNotBreakTheSession) {
    ASSERT_EQ(Run(Scripted("flood", "flood") + "," + Scripted("chatter", "chatter")).jobs_failed,
              0);
    EXPECT_TRUE(Result("flood").boxes.back());
    EXPECT_TRUE(Result("chatter").boxes.back());
}

TEST_F(TraxClientTest, BadParametersAreAConfigErrorOrARefusalNamingTheKey) {
    // Typed by the schema: a config error before any job.
    EXPECT_THROW(
        Run(R"({"name": "t", "plugin": "trax", "type": "trax", "parameters": {"command": "python3"}})"),
        Error);
    EXPECT_THROW(Run(Scripted("t", "ok", -1, R"(, "image_format": "jpeg")")), Error);
    EXPECT_THROW(Run(Scripted("t", "ok", -1, R"(, "timeout_s": -1)")), Error);
    // What only create() can judge: the job fails with the plugin's refusal.
    Run(R"({"name": "empty", "plugin": "trax", "type": "trax"})");
    EXPECT_NE(Failure("empty").find(
                  "trax/trax: rejected its parameters: parameter 'command' for trax/trax must "
                  "name the tracker program"),
              std::string::npos)
        << Failure("empty");
    Run(R"({"name": "missing", "plugin": "trax", "type": "trax", "parameters": {"command": ["no-such-tracker-xyz"]}})");
    EXPECT_NE(Failure("missing").find(
                  "could not be started: cannot start the tracker: 'no-such-tracker-xyz' is not "
                  "on PATH"),
              std::string::npos)
        << Failure("missing");
}

TEST_F(TraxClientTest, ParallelJobsRunOneTrackerProcessEach) {
    SyntheticSequenceSpec other = spec_;
    other.name = "other";
    testing::WritePtbSequence(dir_.Path() / "data", other);
    const RunSummary summary = Run(Scripted("ok", "ok") + "," + Scripted("crash", "crash", 3), 2);
    EXPECT_EQ(summary.jobs_run, 4);
    EXPECT_EQ(summary.jobs_failed, 2);
    EXPECT_TRUE(Result("ok").ok);
}

}  // namespace
}  // namespace rgbdbench::harness
