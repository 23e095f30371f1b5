// Why an isolated job (one run in its own process, IsolatedJob.h) failed, in words, from what
// the parent saw of the child: its wait status, how far it got, its last line on stderr.
#pragma once

#include <string>

namespace rgbdbench::harness {

// How a job's child process ended.
struct ChildEnd {
    int wait_status = 0;           // from waitpid()
    bool killed_for_time = false;  // the parent killed it: no progress within the time limit
    double time_limit_s = 0;       // the limit it was killed at
    bool started = false;          // it had set the job up (plugins and data loaded)
    int frames_done = 0;           // frames it reported finished; frame frames_done + 1 was running
    int frame_count = 0;           // frames of the sequence
    std::string last_error_line;   // its last non-empty stderr line, "" if none
};

// "" when the child exited with status 0 (its stored result tells the outcome); otherwise one
// line for the failed job, e.g.
//   "crashed at frame 4: signal 11 (Segmentation fault)"
//   "aborted at frame 4 (signal 6): <its last stderr line>"
//   "frame 4 exceeded the per-frame time limit of 5 s"
//   "exited with status 3 at frame 4: <its last stderr line>"
// Frames count from 1 (the initialisation frame) as in the harness's other messages ("update
// failed on frame 4"); the plugin API's frame_index of that frame is 3.
std::string DescribeChildFailure(const ChildEnd& end);

}  // namespace rgbdbench::harness
