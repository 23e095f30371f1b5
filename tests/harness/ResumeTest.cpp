// kill -9 in the middle of a run, then the same command again: finished jobs are not redone and
// nothing half-written is taken for a result.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "TestData.h"
#include "harness/results/ResultStore.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;

pid_t Spawn(const std::vector<std::string>& arguments, const fs::path& log) {
    const pid_t pid = fork();
    if (pid == 0) {
        std::vector<char*> argv;
        for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        FILE* out = freopen(log.c_str(), "w", stderr);
        (void)out;
        execv(argv[0], argv.data());
        _exit(127);
    }
    return pid;
}

int CountDone(const ResultStore& store, int sequences) {
    int done = 0;
    for (int i = 0; i < sequences; ++i) {
        std::string problem;
        const auto job =
            store.ReadJob(store.JobPath("Slow", "data", "s" + std::to_string(i)), &problem);
        EXPECT_TRUE(problem.empty()) << problem;  // never a half-written file
        if (job && job->ok) ++done;
    }
    return done;
}

TEST(Resume, KillDashNineThenRerunSkipsFinishedJobs) {
    testing::TemporaryFolder dir("resume");
    const int sequences = 6;
    for (int i = 0; i < sequences; ++i) {
        testing::SyntheticSequenceSpec spec;
        spec.name = "s" + std::to_string(i);
        spec.frames = 15;  // 14 updates x 20 ms: about 0.3 s a job
        testing::WritePtbSequence(dir.Path() / "data", spec);
    }
    testing::WriteText(dir.Path() / "exp.json",
                       std::string(R"({"name": "r", "output": "out", "jobs": 1, "profiles": ["ptb"],
                          "datasets": [{"path": "data"}],
                          "trackers": [{"name": "Slow", "plugin": ")") +
                           RGBDBENCH_MISBEHAVING_PLUGIN + R"(", "type": "slow"}]})");
    const std::vector<std::string> command = {RGBDBENCH_CLI, "run",
                                              (dir.Path() / "exp.json").string(), "--no-report"};
    const ResultStore store(dir.Path() / "out");

    const pid_t first = Spawn(command, dir.Path() / "first.log");
    // Wait until at least one job is stored, then kill without warning.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (CountDone(store, sequences) < 2 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    kill(first, SIGKILL);
    int status = 0;
    waitpid(first, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
    const int done_before = CountDone(store, sequences);
    ASSERT_GE(done_before, 2);
    ASSERT_LT(done_before, sequences);

    const pid_t second = Spawn(command, dir.Path() / "second.log");
    waitpid(second, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    EXPECT_EQ(CountDone(store, sequences), sequences);
    std::ifstream log(dir.Path() / "second.log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find(std::to_string(done_before) + " already done"), std::string::npos) << text;
    EXPECT_NE(text.find(std::to_string(sequences - done_before) + " jobs run (0 failed)"),
              std::string::npos)
        << text;
}

}  // namespace
}  // namespace rgbdbench::harness
