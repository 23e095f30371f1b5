// `run --isolate`: each job in its own process. A tracker that segfaults, aborts, exits, throws
// or hangs fails its own job with the reason, the other jobs are scored, `report` and `eval`
// show the failures as failed (never 0), and no process is left behind, also after kill -9.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/config/ExperimentConfig.h"
#include "harness/results/ResultStore.h"
#include "harness/run/ChildFailure.h"
#include "harness/run/ExperimentPlan.h"

extern char** environ;

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;

// Starts the CLI with stdout and stderr into `log` (fd 3 onto /dev/null, so that run-job
// started by hand sees no pipe there). Returns its pid.
pid_t StartCli(const std::vector<std::string>& arguments, const fs::path& log) {
    std::vector<std::string> all = {RGBDBENCH_CLI};
    all.insert(all.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addopen(&actions, 3, "/dev/null", O_RDONLY, 0);
    pid_t pid = -1;
    const int failed = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    EXPECT_EQ(failed, 0) << "cannot start " << argv[0];
    return pid;
}

std::string ReadText(const fs::path& path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct CliRun {
    int exit_code = -1;  // -1: killed by a signal
    std::string output;  // stdout and stderr
};

CliRun RunCli(const std::vector<std::string>& arguments, const fs::path& log) {
    const pid_t pid = StartCli(arguments, log);
    int status = 0;
    waitpid(pid, &status, 0);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadText(log)};
}

// A /proc file of a process, or "" when the process ended before or while it was read (reading
// the file of a process that is gone fails with ESRCH, which failed CI under ASan once).
std::string ProcText(const fs::path& file) {
    try {
        return ReadText(file);
    } catch (const std::exception&) {
        return "";
    }
}

// Pids of live processes whose command line contains `text` (the test's temporary folder: every
// process of a run, the children included, names its config there).
std::vector<int> ProcessesMentioning(const std::string& text) {
    std::vector<int> found;
    for (const auto& entry : fs::directory_iterator("/proc")) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::string command = ProcText(entry.path() / "cmdline");
        for (char& c : command)
            if (c == '\0') c = ' ';
        if (command.find(text) != std::string::npos && std::stoi(name) != getpid())
            found.push_back(std::stoi(name));
    }
    return found;
}

// Pids of live processes whose environment holds `entry` ("NAME=value"): what a process started
// by a test inherits, whatever its command line.
std::vector<int> ProcessesWithEnvironment(const std::string& entry) {
    std::vector<int> found;
    for (const auto& process : fs::directory_iterator("/proc")) {
        const std::string name = process.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        const std::string environment = ProcText(process.path() / "environ");
        if (environment.find(entry + '\0') != std::string::npos ||
            (environment.size() >= entry.size() &&
             environment.compare(environment.size() - entry.size(), entry.size(), entry) == 0))
            if (std::stoi(name) != getpid()) found.push_back(std::stoi(name));
    }
    return found;
}

// Waits (up to `patience`) for every process mentioning `text` to be gone.
std::vector<int> SurvivorsAfter(const std::string& text, std::chrono::milliseconds patience) {
    const auto deadline = std::chrono::steady_clock::now() + patience;
    std::vector<int> left = ProcessesMentioning(text);
    while (!left.empty() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        left = ProcessesMentioning(text);
    }
    return left;
}

// Waits (up to 5 s) until `count` processes mention `text`.
// Whether, within 5 s, one look at the process table finds exactly count processes mentioning
// text. (One sample decides: a second look after the first had found them could catch a job's
// process ending between the two, which failed CI once.)
bool SeeProcesses(const std::string& text, size_t count) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    do {
        if (ProcessesMentioning(text).size() == count) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    } while (std::chrono::steady_clock::now() < deadline);
    return false;
}

std::string Tracker(const std::string& name, const std::string& type) {
    return R"({"name": ")" + name + R"(", "plugin": ")" + RGBDBENCH_MISBEHAVING_PLUGIN +
           R"(", "type": ")" + type + R"("})";
}

void WriteSequences(const fs::path& folder, int count, int frames) {
    for (int i = 0; i < count; ++i) {
        testing::SyntheticSequenceSpec spec;
        spec.name = "s" + std::to_string(i);
        spec.frames = frames;
        testing::WritePtbSequence(folder, spec);
    }
}

TEST(Isolate, EachFaultFailsItsOwnJobWithTheReasonAndTheRestIsScored) {
    testing::TemporaryFolder dir("isolate");
    WriteSequences(dir.Path() / "data", 1, 10);  // a job's process costs ~0.1-0.3 s to start
    testing::WriteText(dir.Path() / "exp.json",
                       R"({"name": "iso", "output": "out", "jobs": 2, "profiles": ["ptb"],
                           "datasets": [{"path": "data"}], "trackers": [
                           {"name": "Good", "plugin": "example", "type": "template_matcher"},)" +
                           Tracker("Segv", "segfault_at_3") + "," + Tracker("Abort", "abort_at_3") +
                           "," + Tracker("Exit", "exit_at_3") + "," + Tracker("Hang", "hang_at_3") +
                           "," + Tracker("Throws", "throw_at_3") + "]}");
    const std::string config = (dir.Path() / "exp.json").string();
    const auto start = std::chrono::steady_clock::now();
    const CliRun run =
        RunCli({"run", config, "--isolate", "--frame-timeout", "3"}, dir.Path() / "run.log");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Failed jobs make `run` exit 1, as without --isolate; the hang (60 s) was cut at 3 s. (At
    // 1 s, a sanitizer build on a loaded machine once took longer than that for a good
    // tracker's first frame.)
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_LT(seconds, 30) << run.output;
    EXPECT_NE(run.output.find("6 jobs run (5 failed)"), std::string::npos) << run.output;
    // A child's stderr reaches the run's log, labelled with its job.
    EXPECT_NE(run.output.find("Abort on data/s0: misbehaving: abort_at_3 gives up"),
              std::string::npos)
        << run.output;

    const ResultStore store(dir.Path() / "out");
    const std::vector<std::pair<std::string, std::string>> reasons = {
        {"Segv", "crashed at frame 4: signal 11 (Segmentation fault)"},
        {"Abort",
         "aborted at frame 4 (signal 6): misbehaving: abort_at_3 gives up at frame index 3"},
        {"Exit", "exited with status 3 at frame 4: misbehaving: exit_at_3 quits at frame index 3"},
        {"Hang", "frame 4 exceeded the per-frame time limit of 3 s"},
        {"Throws",
         "misbehaving/throw_at_3: update failed on frame 4: deliberate failure at frame index 3"}};
    for (const std::string sequence : {"s0"}) {
        const auto good = store.ReadJob(store.JobPath("Good", "data", sequence));
        ASSERT_TRUE(good) << sequence;
        EXPECT_TRUE(good->ok) << good->error;
        EXPECT_EQ(good->FrameCount(), 10);
        for (const auto& [variant, reason] : reasons) {
            std::string problem;
            const auto failed = store.ReadJob(store.JobPath(variant, "data", sequence), &problem);
            ASSERT_TRUE(failed) << variant << " on " << sequence << ": " << problem;
            EXPECT_FALSE(failed->ok) << variant;
            EXPECT_EQ(failed->error, reason) << variant << " on " << sequence;
            EXPECT_EQ(failed->FrameCount(), 0) << variant;
            EXPECT_EQ(failed->variant, variant);
            EXPECT_EQ(failed->sequence, sequence);
            EXPECT_FALSE(failed->job_key.empty());
            EXPECT_NE(
                run.output.find("failed: " + variant + " on data/" + sequence + ": " + reason),
                std::string::npos)
                << run.output;
        }
    }
    EXPECT_TRUE(ProcessesMentioning(dir.Path().string()).empty())
        << "a job's process outlived the run";

    // eval: the good tracker scored, every other one failed with no number.
    const CliRun eval = RunCli({"eval", "--results", (dir.Path() / "out").string(), "--json"},
                               dir.Path() / "eval.log");
    ASSERT_EQ(eval.exit_code, 0) << eval.output;
    const auto json = nlohmann::json::parse(eval.output);
    EXPECT_GT(json.at("trackers").at("Good").at("success50").get<double>(), 0.9);
    for (const auto& [variant, reason] : reasons) {
        const auto& scores = json.at("trackers").at(variant);
        EXPECT_EQ(scores.at("failed_jobs"), 1) << variant;
        EXPECT_TRUE(scores.at("auc").is_null()) << variant << ": " << scores.dump();
        EXPECT_TRUE(scores.at("success50").is_null()) << variant;
    }
    // report: each failed variant's row reads "failed", with the reason beneath the table.
    const CliRun report =
        RunCli({"report", (dir.Path() / "out").string(), "--out", (dir.Path() / "report").string()},
               dir.Path() / "report.log");
    ASSERT_EQ(report.exit_code, 0) << report.output;
    const std::string markdown = ReadText(dir.Path() / "report" / "report.md");
    for (const auto& [variant, reason] : reasons) {
        const size_t row = markdown.find("| " + variant + " |");
        ASSERT_NE(row, std::string::npos) << variant << "\n" << markdown;
        const std::string line = markdown.substr(row, markdown.find('\n', row) - row);
        EXPECT_NE(line.find("| failed |"), std::string::npos) << line;
        EXPECT_EQ(line.find("0.0"), std::string::npos)
            << "a failed job scored as a number: " << line;
        EXPECT_NE(markdown.find(variant + ": 1 of 1 jobs failed"), std::string::npos)
            << variant << "\n"
            << markdown;
    }
    EXPECT_NE(markdown.find("frame 4 exceeded the per-frame time limit of 3 s"), std::string::npos)
        << markdown;

    // Failed jobs are retried by the next run, as without --isolate; the good ones are done.
    const CliRun plan = RunCli({"plan", config}, dir.Path() / "plan.log");
    EXPECT_EQ(plan.exit_code, 0) << plan.output;
    EXPECT_NE(plan.output.find("1 done, 5 pending"), std::string::npos) << plan.output;
}

// Finished (ok) results among the stored files; every stored file must read back whole.
int CountStored(const ResultStore& store) {
    const fs::path folder = store.Root() / "jobs" / "Slow" / "data";
    if (!fs::is_directory(folder)) return 0;
    int done = 0;
    for (const auto& entry : fs::directory_iterator(folder)) {
        if (entry.path().extension() != ".json") continue;
        std::string problem;
        const auto job = store.ReadJob(entry.path(), &problem);
        EXPECT_TRUE(problem.empty()) << problem;
        done += job && job->ok ? 1 : 0;
    }
    return done;
}

TEST(Isolate, AProcessTheTrackerStartedDoesNotKeepTheJobWaiting) {
    testing::TemporaryFolder dir("isolate-spawn");
    WriteSequences(dir.Path() / "data", 1, 5);
    testing::WriteText(dir.Path() / "exp.json",
                       R"({"name": "spawn", "output": "out", "profiles": ["ptb"],
                           "datasets": [{"path": "data"}], "trackers": [)" +
                           Tracker("Spawns", "spawns_sleeper") + "]}");
    const auto start = std::chrono::steady_clock::now();
    // Every process of this run, the tracker's sleeper included, inherits the tag.
    const std::string tag = "RGBDBENCH_TEST_TAG=" + dir.Path().string();
    setenv("RGBDBENCH_TEST_TAG", dir.Path().c_str(), 1);
    // No time limit: before, the run waited for the sleeper (37 s) to close its stderr.
    const CliRun run =
        RunCli({"run", (dir.Path() / "exp.json").string(), "--isolate", "--frame-timeout", "0"},
               dir.Path() / "run.log");
    unsetenv("RGBDBENCH_TEST_TAG");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Issue 14: the job's process group is ended with the job, so the sleeper is gone too.
    std::vector<int> survivors = ProcessesWithEnvironment(tag);
    for (int i = 0; i < 100 && !survivors.empty(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        survivors = ProcessesWithEnvironment(tag);
    }
    for (const int pid : survivors) kill(pid, SIGKILL);
    EXPECT_TRUE(survivors.empty()) << "a process the tracker started outlived its job";
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_LT(seconds, 20) << run.output;
    const ResultStore store(dir.Path() / "out");
    const auto job = store.ReadJob(store.JobPath("Spawns", "data", "s0"));
    ASSERT_TRUE(job);
    EXPECT_TRUE(job->ok) << job->error;
    EXPECT_EQ(job->FrameCount(), 5);
}

TEST(Isolate, KillDashNineOfTheRunTakesItsJobsAlongAndTheRerunResumes) {
    testing::TemporaryFolder dir("isolate-kill");
    const int sequences = 5;
    WriteSequences(dir.Path() / "data", sequences, 15);  // 14 updates x 20 ms a job
    testing::WriteText(dir.Path() / "exp.json",
                       R"({"name": "k", "output": "out", "jobs": 2, "profiles": ["ptb"],
                           "datasets": [{"path": "data"}], "trackers": [)" +
                           Tracker("Slow", "slow") + "]}");
    const std::string config = (dir.Path() / "exp.json").string();
    const ResultStore store(dir.Path() / "out");

    const pid_t first =
        StartCli({"run", config, "--isolate", "--no-report"}, dir.Path() / "first.log");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (CountStored(store) < 2 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    // The run and its two jobs' processes (between two jobs a worker may have none for a moment).
    ASSERT_TRUE(SeeProcesses(config, 3));
    kill(first, SIGKILL);
    int status = 0;
    waitpid(first, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
    // The children die with their parent (PR_SET_PDEATHSIG), they do not run on as orphans.
    EXPECT_TRUE(SurvivorsAfter(config, std::chrono::seconds(5)).empty());
    const int done_before = CountStored(store);
    ASSERT_GE(done_before, 2);
    ASSERT_LT(done_before, sequences);

    const CliRun second =
        RunCli({"run", config, "--isolate", "--no-report"}, dir.Path() / "second.log");
    EXPECT_EQ(second.exit_code, 0) << second.output;
    EXPECT_EQ(CountStored(store), sequences);
    EXPECT_NE(second.output.find(std::to_string(done_before) + " already done"), std::string::npos)
        << second.output;
    // A child stores the very result an in-process run would: same key, so nothing is redone.
    const CliRun third = RunCli({"run", config, "--no-report"}, dir.Path() / "third.log");
    EXPECT_EQ(third.exit_code, 0) << third.output;
    EXPECT_NE(third.output.find(std::to_string(sequences) + " already done, 0 to run"),
              std::string::npos)
        << third.output;
}

// Children blocked inside a tracker write nothing, so no broken pipe would end them: only
// PR_SET_PDEATHSIG does.
TEST(Isolate, SigtermOfTheRunEndsJobsBlockedInTheTracker) {
    testing::TemporaryFolder dir("isolate-term");
    WriteSequences(dir.Path() / "data", 2, 10);
    testing::WriteText(dir.Path() / "exp.json",
                       R"({"name": "t", "output": "out", "jobs": 2, "profiles": ["ptb"],
                           "datasets": [{"path": "data"}], "trackers": [)" +
                           Tracker("Hang", "hang_at_3") + "]}");
    const std::string config = (dir.Path() / "exp.json").string();
    const pid_t run = StartCli({"run", config, "--isolate", "--frame-timeout", "0", "--no-report"},
                               dir.Path() / "run.log");
    // Both jobs said (through the run's log) that they are going to sleep.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    auto asleep = [&] {
        const std::string log = ReadText(dir.Path() / "run.log");
        return log.find("Hang on data/s0: misbehaving: hang_at_3 sleeps") != std::string::npos &&
               log.find("Hang on data/s1: misbehaving: hang_at_3 sleeps") != std::string::npos;
    };
    while (!asleep() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_TRUE(asleep()) << ReadText(dir.Path() / "run.log");
    ASSERT_EQ(ProcessesMentioning(config).size(), 3u);
    kill(run, SIGTERM);
    int status = 0;
    waitpid(run, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
    const std::vector<int> left = SurvivorsAfter(config, std::chrono::seconds(5));
    EXPECT_TRUE(left.empty()) << left.size() << " job processes outlived the run";
    for (int pid : left) kill(pid, SIGKILL);
    // Nothing was stored for the interrupted jobs: the next run does them.
    EXPECT_FALSE(fs::exists(dir.Path() / "out" / "jobs" / "Hang" / "data" / "s0.json"));
}

TEST(Isolate, FrameTimeoutNeedsIsolateAndTheChildModeIsHidden) {
    testing::TemporaryFolder dir("isolate-cli");
    testing::WriteText(dir.Path() / "exp.json",
                       R"({"name": "x", "datasets": [{"path": "data"}], "trackers": [)" +
                           Tracker("Hang", "hang_at_3") + "]}");
    for (const std::string no_isolate : {"", "--no-isolate"}) {
        std::vector<std::string> arguments = {"run", (dir.Path() / "exp.json").string(),
                                              "--frame-timeout", "5"};
        if (!no_isolate.empty()) arguments.push_back(no_isolate);
        const CliRun timeout = RunCli(arguments, dir.Path() / "timeout.log");
        EXPECT_EQ(timeout.exit_code, 2);
        EXPECT_NE(timeout.output.find(
                      "rgbdbench: error: --frame-timeout applies to isolated runs only: add "
                      "--isolate (or \"isolate\": true in the config)"),
                  std::string::npos)
            << timeout.output;
    }

    const CliRun help = RunCli({"--help"}, dir.Path() / "help.log");
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.output.find("run"), std::string::npos);
    EXPECT_EQ(help.output.find("run-job"), std::string::npos) << help.output;

    // Started by hand (no progress pipe on descriptor 3): one clear line, before any work.
    const CliRun by_hand =
        RunCli({"run-job", (dir.Path() / "exp.json").string(), "--position", "0", "--key", "k"},
               dir.Path() / "by_hand.log");
    EXPECT_EQ(by_hand.exit_code, 2);
    EXPECT_NE(by_hand.output.find(
                  "rgbdbench: error: run-job is the child process of `rgbdbench run --isolate`"),
              std::string::npos)
        << by_hand.output;
}

// "isolate" and "frame_timeout_s" in the config; --frame-timeout overrides the latter.
TEST(Isolate, TheConfigCanAskForIsolation) {
    testing::TemporaryFolder dir("isolate-config");
    WriteSequences(dir.Path() / "data", 1, 6);
    testing::WriteText(
        dir.Path() / "exp.json",
        R"({"name": "c", "output": "out", "profiles": ["ptb"], "datasets": [{"path": "data"}],
                           "isolate": true, "frame_timeout_s": 30, "trackers": [)" +
            Tracker("Hang", "hang_at_3") + "]}");
    const CliRun run =
        RunCli({"run", (dir.Path() / "exp.json").string(), "--frame-timeout", "3", "--no-report"},
               dir.Path() / "run.log");
    EXPECT_EQ(run.exit_code, 1) << run.output;
    EXPECT_NE(run.output.find(
                  "failed: Hang on data/s0: frame 4 exceeded the per-frame time limit of 3 s"),
              std::string::npos)
        << run.output;

    testing::WriteText(
        dir.Path() / "bad.json",
        R"({"name": "c", "datasets": [{"path": "data"}], "frame_timeout_s": -1, "trackers": [)" +
            Tracker("Hang", "hang_at_3") + "]}");
    try {
        ReadExperimentConfig(dir.Path() / "bad.json");
        ADD_FAILURE() << "a negative frame_timeout_s was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.json: frame_timeout_s: must be >= 0"),
                  std::string::npos)
            << e.what();
    }
}

// The child plans with only_position: it must find the very job the parent planned there.
TEST(Isolate, APlanOfOneJobIsThatJobOfTheFullPlan) {
    testing::TemporaryFolder dir("isolate-plan");
    WriteSequences(dir.Path() / "data", 3, 4);
    testing::WriteText(
        dir.Path() / "exp.json",
        R"({"name": "p", "output": "out", "profiles": ["ptb"], "datasets": [{"path": "data"}],
                           "trackers": [{"name": "TM", "plugin": "example", "type": "template_matcher"},)" +
            Tracker("Slow", "slow") + "]}");
    const ExperimentConfig config = ReadExperimentConfig(dir.Path() / "exp.json");
    const PluginRegistry registry({RGBDBENCH_PLUGIN_DIR});
    std::ostringstream log;
    const auto full = PlanExperiment(config, registry, {}, log);
    ASSERT_EQ(full->jobs.size(), 6u);
    for (int position = 0; position < 6; ++position) {
        PlanOptions options;
        options.only_position = position;
        const auto one = PlanExperiment(config, registry, options, log);
        ASSERT_EQ(one->jobs.size(), 1u);
        EXPECT_EQ(one->total_jobs, 6);
        const PlannedJob& expected = full->jobs[static_cast<size_t>(position)];
        EXPECT_EQ(one->jobs[0].position, position);
        EXPECT_EQ(one->jobs[0].job.key, expected.job.key);
        EXPECT_EQ(one->jobs[0].job.result_path, expected.job.result_path);
        EXPECT_EQ(one->jobs[0].job.sequence_fingerprint, expected.job.sequence_fingerprint);
    }
    PlanOptions beyond;
    beyond.only_position = 6;
    EXPECT_TRUE(PlanExperiment(config, registry, beyond, log)->jobs.empty());
}

TEST(ChildFailure, SaysHowAndWhereTheJobsProcessEnded) {
    ChildEnd end;
    end.started = true;
    end.frames_done = 3;
    end.frame_count = 10;
    end.wait_status = W_EXITCODE(0, 0);
    EXPECT_EQ(DescribeChildFailure(end), "");  // a clean exit: the stored result tells

    end.wait_status = W_EXITCODE(0, SIGSEGV);
    EXPECT_EQ(DescribeChildFailure(end), "crashed at frame 4: signal 11 (Segmentation fault)");
    end.wait_status = W_EXITCODE(0, SIGKILL);  // e.g. the kernel's OOM killer
    EXPECT_EQ(DescribeChildFailure(end), "crashed at frame 4: signal 9 (Killed)");
    end.wait_status = W_EXITCODE(0, SIGABRT);
    end.last_error_line = "tracker.cpp:12: Update: Assertion `ok' failed.";
    EXPECT_EQ(DescribeChildFailure(end),
              "aborted at frame 4 (signal 6): tracker.cpp:12: Update: Assertion `ok' failed.");
    end.wait_status = W_EXITCODE(3, 0);
    end.frames_done = 10;
    EXPECT_EQ(DescribeChildFailure(end), "exited with status 3 after its last frame: "
                                         "tracker.cpp:12: Update: Assertion `ok' failed.");

    end.started = false;
    end.frames_done = 0;
    end.last_error_line = "rgbdbench: error: exp.json: no such file";
    end.wait_status = W_EXITCODE(2, 0);
    EXPECT_EQ(DescribeChildFailure(end),
              "exited with status 2 while starting (loading the plugins and the data): rgbdbench: "
              "error: exp.json: no such file");

    end.killed_for_time = true;
    end.wait_status = W_EXITCODE(0, SIGKILL);
    end.time_limit_s = 60;
    EXPECT_EQ(DescribeChildFailure(end),
              "did not start within 60 s (loading the plugins and the data)");
    end.started = true;
    end.frames_done = 16;
    end.frame_count = 20;
    end.time_limit_s = 2.5;
    EXPECT_EQ(DescribeChildFailure(end), "frame 17 exceeded the per-frame time limit of 2.5 s");
    end.frames_done = 0;
    EXPECT_EQ(DescribeChildFailure(end), "frame 1 exceeded the per-frame time limit of 2.5 s");
    end.frames_done = 20;
    EXPECT_EQ(DescribeChildFailure(end), "did not store its result within 2.5 s of its last frame");
}

}  // namespace
}  // namespace rgbdbench::harness
