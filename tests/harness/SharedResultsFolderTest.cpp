// Several writers in one results folder, as the shards of a Slurm job array on a shared file
// system: atomic files from concurrent processes, the manifest every shard writes, and real
// `rgbdbench run --shard K/N` processes started together.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "TestData.h"
#include "harness/common/AtomicFile.h"
#include "harness/common/Error.h"
#include "harness/eval/EvaluateRun.h"
#include "harness/results/ResultStore.h"

extern char** environ;

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;
using testing::TemporaryFolder;

std::string ReadText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<std::string> TemporaryFilesUnder(const fs::path& folder) {
    std::vector<std::string> found;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
        if (entry.path().filename().string().find(".tmp.") != std::string::npos)
            found.push_back(entry.path().string());
    return found;
}

// Forks `count` processes that wait on one pipe, so that all start writing at the same instant;
// child k runs body(k) and exits 0, or 1 after printing the Error. Returns the exit codes.
template <typename Body>
std::vector<int> RunTogether(int count, Body body) {
    int gate[2];
    if (pipe(gate) != 0) return {};
    std::vector<pid_t> children;
    for (int k = 0; k < count; ++k) {
        const pid_t pid = fork();
        if (pid == 0) {
            close(gate[1]);
            char byte;
            while (read(gate[0], &byte, 1) > 0) {
            }
            int code = 0;
            try {
                body(k);
            } catch (const std::exception& e) {
                std::fprintf(stderr, "writer %d: %s\n", k, e.what());
                code = 1;
            }
            _exit(code);
        }
        children.push_back(pid);
    }
    close(gate[0]);
    close(gate[1]);  // opens the gate: every child's read returns 0
    std::vector<int> codes;
    for (const pid_t pid : children) {
        int status = 0;
        waitpid(pid, &status, 0);
        codes.push_back(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    return codes;
}

TEST(AtomicFile, ConcurrentProcessesLeaveOneWholeVersionAndNoTemporaryFiles) {
    TemporaryFolder dir("atomic-concurrent");
    // The folders do not exist yet: every writer also races to create them.
    const fs::path shared = dir.Path() / "jobs" / "V" / "data" / "seq.json";
    constexpr int kWriters = 4, kRounds = 8;
    auto content = [](int writer) {
        return std::string(64 * 1024, static_cast<char>('a' + writer)) + "\n";
    };
    const std::vector<int> codes = RunTogether(kWriters, [&](int k) {
        for (int round = 0; round < kRounds; ++round) {
            WriteFileAtomically(shared, content(k));
            WriteFileAtomically(shared.parent_path() / ("own-" + std::to_string(k) + "-" +
                                                        std::to_string(round) + ".json"),
                                content(k));
        }
    });
    EXPECT_EQ(codes, std::vector<int>(kWriters, 0));
    const std::string final_text = ReadText(shared);
    bool whole = false;
    for (int k = 0; k < kWriters; ++k) whole = whole || final_text == content(k);
    EXPECT_TRUE(whole) << "the file mixes writers or is truncated (" << final_text.size()
                       << " bytes)";
    for (int k = 0; k < kWriters; ++k)
        for (int round = 0; round < kRounds; ++round)
            EXPECT_EQ(ReadText(shared.parent_path() / ("own-" + std::to_string(k) + "-" +
                                                       std::to_string(round) + ".json")),
                      content(k));
    EXPECT_EQ(TemporaryFilesUnder(dir.Path()), std::vector<std::string>{});
}

// Host names can repeat across nodes (containers, names cut short), so the temporary name of
// another writer may come up; it must be skipped, never truncated and renamed as ours.
TEST(AtomicFile, NeverWritesIntoATemporaryFileThatExists) {
    TemporaryFolder dir("atomic-exclusive");
    // Learn this process's next temporary name: a name too long to create fails, and the error
    // names the temporary file "<target>.tmp.<host>.<pid>.<counter>".
    std::string message;
    try {
        WriteFileAtomically(dir.Path() / std::string(250, 'x'), "never");
    } catch (const Error& e) {
        message = e.what();
    }
    const size_t colon = message.find(": cannot create");
    ASSERT_NE(colon, std::string::npos) << message;
    const size_t dot = message.rfind('.', colon);
    const unsigned last =
        static_cast<unsigned>(std::stoul(message.substr(dot + 1, colon - dot - 1)));
    char host[64] = "host";
    gethostname(host, sizeof host - 1);
    const fs::path target = dir.Path() / "seq.json";
    const std::string prefix =
        target.string() + ".tmp." + host + "." + std::to_string(getpid()) + ".";
    for (unsigned next = last + 1; next <= last + 2; ++next)
        testing::WriteText(prefix + std::to_string(next), "another writer's, half written");

    WriteFileAtomically(target, "ours\n");
    EXPECT_EQ(ReadText(target), "ours\n");
    for (unsigned next = last + 1; next <= last + 2; ++next)
        EXPECT_EQ(ReadText(prefix + std::to_string(next)), "another writer's, half written");
}

RunManifest Manifest(const std::string& experiment, int variants) {
    RunManifest m;
    m.experiment = experiment;
    m.config_file = "/configs/" + experiment + ".json";
    m.profiles = {"ptb"};
    for (int v = 0; v < variants; ++v) {
        const std::string name = "T" + std::to_string(v);
        m.variants.push_back(
            {name, name, "example", "1", "template_matcher", nlohmann::json::object()});
    }
    m.sequences.push_back({"data",
                           "alpha",
                           "f1",
                           2,
                           {metrics::Box{1, 2, 3, 4}, std::nullopt},
                           "gt.txt",
                           "",
                           {"rigid"},
                           {}});
    return m;
}

ino_t Inode(const fs::path& path) {
    struct stat s {};
    stat(path.c_str(), &s);
    return s.st_ino;
}

// The shards of one sweep, started together into a new folder: a shard that finds no manifest
// and then looks for foreign files may find the manifest a sibling wrote in between. Each round
// starts the writers a few microseconds apart, so that some look just as another renames its
// manifest into place (the race CI's ThreadSanitizer timing once hit through the CLI). The test
// depends on timing: before the fix it failed on round 1 in 3 of 3 runs on a 2-core VM.
TEST(ResultStore, ShardsWritingTheFirstManifestTogetherAllSucceed) {
    TemporaryFolder dir("manifest-together");
    constexpr int kWriters = 6, kRounds = 40;
    for (int round = 0; round < kRounds; ++round) {
        const fs::path folder = dir.Path() / std::to_string(round);
        const std::vector<int> codes = RunTogether(kWriters, [&](int k) {
            usleep(static_cast<useconds_t>(((k * 37 + round * 11) % 23) * 20));
            ResultStore(folder).WriteManifest(Manifest("sweep", 2));
        });
        ASSERT_EQ(codes, std::vector<int>(kWriters, 0)) << "round " << round;
        EXPECT_EQ(ResultStore(folder).ReadManifest().variants.size(), 2u);
    }
}

TEST(ResultStore, AManifestThatCannotBeReadIsRefusedNeverReplaced) {
    TemporaryFolder dir("manifest-unreadable");
    const fs::path path = dir.Path() / "manifest.json";
    fs::create_symlink(dir.Path() / "gone.json", path);  // dangling: there, but cannot be opened
    try {
        ResultStore(dir.Path()).WriteManifest(Manifest("sweep", 2));
        ADD_FAILURE() << "an unreadable manifest was replaced";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.string() + ": cannot be read"), std::string::npos) << what;
    }
    EXPECT_TRUE(fs::is_symlink(path));
    EXPECT_FALSE(fs::exists(dir.Path() / "gone.json"));
}

TEST(ResultStore, KeepsASiblingShardsManifestAndRefusesAnotherExperiments) {
    TemporaryFolder dir("manifest");
    const ResultStore store(dir.Path());
    const fs::path path = dir.Path() / "manifest.json";
    store.WriteManifest(Manifest("sweep", 2));
    const ino_t first = Inode(path);
    // A sibling shard: the same manifest is accepted and the file is not replaced.
    store.WriteManifest(Manifest("sweep", 2));
    EXPECT_EQ(Inode(path), first);
    // The same experiment with its config changed (a tracker added): the manifest follows it.
    store.WriteManifest(Manifest("sweep", 3));
    EXPECT_EQ(store.ReadManifest().variants.size(), 3u);
    // Another experiment into the same folder would mix two runs: refused, file unchanged.
    const std::string before = ReadText(path);
    try {
        store.WriteManifest(Manifest("other", 1));
        ADD_FAILURE() << "another experiment's manifest was accepted";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.string()), std::string::npos) << what;
        EXPECT_NE(what.find("'sweep' (/configs/sweep.json), not 'other'"), std::string::npos)
            << what;
    }
    EXPECT_EQ(ReadText(path), before);
    // A manifest that cannot be read (not ours, or damaged) is replaced as before.
    testing::WriteText(path, "{\"format\": \"rgbdbench-ru");
    store.WriteManifest(Manifest("other", 1));
    EXPECT_EQ(store.ReadManifest().experiment, "other");
}

// Starts `rgbdbench ARGS...` with stdout and stderr into `log`; returns its pid.
pid_t SpawnCli(const std::vector<std::string>& arguments, const fs::path& log) {
    std::vector<std::string> storage = {RGBDBENCH_CLI};
    storage.insert(storage.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (auto& a : storage) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = -1;
    if (posix_spawn(&pid, RGBDBENCH_CLI, &actions, nullptr, argv.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

int Wait(pid_t pid) {
    int status = 0;
    if (pid < 0 || waitpid(pid, &status, 0) != pid) return -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(SharedResultsFolder, ShardsStartedTogetherAllSucceedAndMergeLikeALocalRun) {
    TemporaryFolder dir("shared-folder");
    for (const char* name : {"alpha", "beta"}) {
        testing::SyntheticSequenceSpec spec;
        spec.name = name;
        spec.start_x = name[0] == 'a' ? 40 : 90;
        testing::WritePtbSequence(dir.Path() / "data", spec);
    }
    auto write_config = [&](const std::string& name) {
        const fs::path path = dir.Path() / (name + ".json");
        testing::WriteText(path,
                           R"({"name": ")" + name + R"(", "output": "unused", "profiles": ["ptb"],
            "datasets": [{"path": "data"}],
            "trackers": [{"name": "TM", "plugin": "example", "type": "template_matcher"},
                         {"name": "KCF", "plugin": "opencv", "type": "kcf"},
                         {"name": "MOSSE", "plugin": "opencv", "type": "mosse"}]})");
        return path.string();
    };
    const std::string config = write_config("sweep");
    const std::string shared = (dir.Path() / "shared").string();
    constexpr int kShards = 3;
    std::vector<pid_t> shards;
    for (int k = 0; k < kShards; ++k)
        shards.push_back(
            SpawnCli({"run", config, "--out", shared, "--shard",
                      std::to_string(k) + "/" + std::to_string(kShards), "--no-report"},
                     dir.Path() / ("shard" + std::to_string(k) + ".log")));
    const pid_t local =
        SpawnCli({"run", config, "--out", (dir.Path() / "local").string(), "--no-report"},
                 dir.Path() / "local.log");
    for (int k = 0; k < kShards; ++k)
        EXPECT_EQ(Wait(shards[k]), 0)
            << ReadText(dir.Path() / ("shard" + std::to_string(k) + ".log"));
    ASSERT_EQ(Wait(local), 0) << ReadText(dir.Path() / "local.log");

    const auto merged = EvaluateRunFolder(shared, {"ptb"});
    const auto alone = EvaluateRunFolder(dir.Path() / "local", {"ptb"});
    ASSERT_EQ(merged.profiles[0].variants.size(), 3u);
    ASSERT_EQ(alone.profiles[0].variants.size(), 3u);
    for (size_t v = 0; v < 3; ++v) {
        const auto& a = merged.profiles[0].variants[v];
        const auto& b = alone.profiles[0].variants[v];
        EXPECT_EQ(a.variant, b.variant);
        EXPECT_EQ(a.jobs_done, 2) << a.variant;
        EXPECT_EQ(a.jobs_failed, 0) << a.variant;
        // Deterministic trackers: the same boxes, so exactly the same scores.
        EXPECT_EQ(a.evaluation.overall.average_overlap, b.evaluation.overall.average_overlap)
            << a.variant;
        EXPECT_EQ(a.evaluation.overall.success_rate, b.evaluation.overall.success_rate)
            << a.variant;
    }
    EXPECT_EQ(TemporaryFilesUnder(shared), std::vector<std::string>{});

    // Another experiment pointed at the same folder stops before running anything.
    const fs::path other_log = dir.Path() / "other.log";
    EXPECT_EQ(Wait(SpawnCli({"run", write_config("other"), "--out", shared, "--shard", "0/2"},
                            other_log)),
              2);
    EXPECT_NE(ReadText(other_log).find("holds experiment 'sweep'"), std::string::npos)
        << ReadText(other_log);
    EXPECT_EQ(ResultStore(shared).ReadManifest().experiment, "sweep");
}

// Shards started on a config whose rendered suite is missing all find it missing at once: one
// renders it while the others wait, then they use it (without the lock, each swapped its own
// render in and deleted the frames its siblings were reading).
TEST(SharedResultsFolder, ShardsFindingTheSuiteMissingRenderItOnce) {
    TemporaryFolder dir("shared-render");
    const fs::path config = dir.Path() / "render.json";
    testing::WriteText(config, R"({"name": "render", "profiles": ["ptb"],
        "datasets": [{"path": "suite", "synthesize": {"suite": "smoke", "seed": 1}}],
        "trackers": [{"name": "TM", "plugin": "example", "type": "template_matcher"}]})");
    constexpr int kShards = 4;
    std::vector<pid_t> shards;
    for (int k = 0; k < kShards; ++k)
        shards.push_back(
            SpawnCli({"run", config.string(), "--out", (dir.Path() / "out").string(), "--shard",
                      std::to_string(k) + "/" + std::to_string(kShards), "--no-report"},
                     dir.Path() / ("shard" + std::to_string(k) + ".log")));
    int renders = 0;
    for (int k = 0; k < kShards; ++k) {
        const int code = Wait(shards[k]);
        const std::string log = ReadText(dir.Path() / ("shard" + std::to_string(k) + ".log"));
        EXPECT_EQ(code, 0) << log;
        renders += log.find("synth: rendering") != std::string::npos ? 1 : 0;
    }
    EXPECT_EQ(renders, 1);
    const auto evaluation = EvaluateRunFolder(dir.Path() / "out", {"ptb"});
    EXPECT_EQ(evaluation.profiles[0].variants[0].jobs_done, 3);
}

}  // namespace
}  // namespace rgbdbench::harness
