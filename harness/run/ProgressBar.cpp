#include "harness/run/ProgressBar.h"

#include <cstdio>

namespace rgbdbench::harness {

ProgressBar::ProgressBar(std::ostream& out, int total_jobs, std::int64_t total_frames,
                         bool interactive)
    : out_(out), total_jobs_(total_jobs), total_frames_(total_frames), interactive_(interactive) {}

void ProgressBar::FrameDone() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++frames_done_;
    const auto now = std::chrono::steady_clock::now();
    if (interactive_ && now - last_draw_ > std::chrono::milliseconds(200)) {
        last_draw_ = now;
        Draw("");
    }
}

void ProgressBar::JobDone(const std::string& label, bool ok, double tracker_fps) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++jobs_done_;
    char line[512];
    std::snprintf(line, sizeof line, "%s %s (%.1f fps)", ok ? "done  " : "FAILED", label.c_str(),
                  tracker_fps);
    Draw(line);
}

void ProgressBar::Message(const std::string& line) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (interactive_) out_ << "\r\033[K";
    out_ << line << "\n" << std::flush;
    if (interactive_) Draw("");
}

void ProgressBar::Finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (interactive_) out_ << "\n";
    out_.flush();
}

void ProgressBar::Draw(const std::string& finished_line) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(frames_done_) / elapsed : 0;
    const double eta = rate > 0 ? static_cast<double>(total_frames_ - frames_done_) / rate : 0;
    const int width = 24;
    const int filled = total_jobs_ > 0 ? width * jobs_done_ / total_jobs_ : width;
    char status[256];
    std::snprintf(status, sizeof status, "[%s%s] %d/%d jobs, %.0f frames/s, ETA %dm%02ds",
                  std::string(static_cast<size_t>(filled), '#').c_str(),
                  std::string(static_cast<size_t>(width - filled), '.').c_str(), jobs_done_,
                  total_jobs_, rate, static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
    if (interactive_) {
        out_ << "\r\033[K";
        if (!finished_line.empty()) out_ << finished_line << "\n";
        out_ << status << std::flush;
    } else if (!finished_line.empty()) {
        out_ << finished_line << "  " << status << "\n" << std::flush;
    }
}

}  // namespace rgbdbench::harness
