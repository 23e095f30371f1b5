// Running one job in its own process (`run --isolate`), so that a plugin that segfaults,
// aborts or hangs fails that job only. The parent execs a fresh copy of its binary in the
// hidden child mode (`rgbdbench run-job ...`) instead of forking: OpenCV and TBB keep thread
// pools in the parent, and a fork of a multi-threaded process may inherit their locks held.
// The child re-plans the same config, checks that the job at its position has the key the
// parent planned, runs it with RunJob and stores the result itself (atomically, through
// ResultStore), reporting progress on file descriptor 3 one line at a time:
//   "ready"      the job is set up; the clock of the first frame starts
//   "frame <i>"  the frame with index i (0: the initialisation frame) is done
//   "stored"     the result file is written
// The parent restarts the per-frame clock at every line and kills the child when a frame takes
// longer than the limit; when the child dies without storing a result, the parent stores a
// failed result saying why (ChildFailure.h).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "harness/results/JobResult.h"
#include "harness/results/ResultStore.h"
#include "harness/run/Job.h"

namespace rgbdbench::harness {

struct IsolationOptions {
    // The child's command line up to the job's own arguments, e.g. {"rgbdbench", "--plugin-dir",
    // "p", "run-job", "exp.json", "--out", "o"}; RunJobIsolated appends --position, --key and
    // --parent. element 0 is only the name the child shows in `ps`: the program is `executable`.
    std::filesystem::path executable =
        "/proc/self/exe";  // the running binary, even if replaced on disk
    std::vector<std::string> command;
    // A frame (the first counts the tracker's creation) that takes longer is killed; 0: no limit.
    // `run` sets it from --frame-timeout or the config's "frame_timeout_s" (default 300).
    double frame_timeout_s = 0;
    // The child's own start-up (loading plugins and data, before "ready") may take this long or
    // the frame limit, whichever is larger; unlimited when frame_timeout_s is 0.
    double startup_timeout_s = 60;
};

struct IsolatedJobOutcome {
    JobResult result;
    bool stored_by_child = false;  // else the caller stores `result` (a failure)
};

// Runs `job` (at `position` in the full job list) in a child process and waits for it. Never
// throws: a child that cannot be started, crashes, exits non-zero, overruns the time limit or
// exits without a readable result gives a failed result with the reason. on_frame is called
// for every frame the child reports; on_child_line for every line the child writes to stderr.
IsolatedJobOutcome RunJobIsolated(const Job& job, int position, const IsolationOptions& options,
                                  const ResultStore& store, const std::function<void()>& on_frame,
                                  const std::function<void(const std::string&)>& on_child_line);

// The child's end of the progress channel. Throws Error when descriptor 3 is not open (the
// child mode was started by hand instead of by `run --isolate`).
class ChildProgress {
public:
    ChildProgress();
    void Ready() const;
    void FrameDone(int index) const;
    void Stored() const;

private:
    void Send(const std::string& line) const;
};

// The descriptor the progress lines travel on, in the child.
constexpr int kChildProgressFd = 3;

}  // namespace rgbdbench::harness
