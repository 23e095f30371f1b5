// Progress of a run on stderr: jobs done / total, frames per second through the trackers, ETA.
// Redraws one line on a terminal; prints a line per finished job otherwise (logs, CI).
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <ostream>
#include <string>

namespace rgbdbench::harness {

class ProgressBar {
public:
    ProgressBar(std::ostream& out, int total_jobs, std::int64_t total_frames, bool interactive);
    void FrameDone();
    void JobDone(const std::string& label, bool ok, double tracker_fps);
    // A line from elsewhere (an isolated job's stderr), printed whole above the progress line.
    void Message(const std::string& line);
    void Finish();

private:
    void Draw(const std::string& finished_line);
    std::ostream& out_;
    std::mutex mutex_;
    const int total_jobs_;
    const std::int64_t total_frames_;
    const bool interactive_;
    int jobs_done_ = 0;
    std::int64_t frames_done_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace rgbdbench::harness
