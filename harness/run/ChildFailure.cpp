#include "harness/run/ChildFailure.h"

#include <sys/wait.h>

#include <csignal>
#include <cstring>
#include <sstream>

namespace rgbdbench::harness {

namespace {

// Where the child was when it ended.
std::string Stage(const ChildEnd& end) {
    if (!end.started) return "while starting (loading the plugins and the data)";
    if (end.frame_count > 0 && end.frames_done >= end.frame_count) return "after its last frame";
    return "at frame " + std::to_string(end.frames_done + 1);
}

std::string Seconds(double seconds) {
    std::ostringstream text;
    text << seconds;  // 1 -> "1", 0.25 -> "0.25"
    return text.str();
}

std::string SignalName(int signal) {
    // sigdescr_np (glibc >= 2.32) is thread-safe, unlike strsignal(): jobs end on several threads.
    const char* name = sigdescr_np(signal);
    return name ? name : "unknown signal";
}

std::string WithLastLine(std::string reason, const ChildEnd& end) {
    if (!end.last_error_line.empty()) reason += ": " + end.last_error_line;
    return reason;
}

}  // namespace

std::string DescribeChildFailure(const ChildEnd& end) {
    if (end.killed_for_time) {
        if (!end.started)
            return "did not start within " + Seconds(end.time_limit_s) +
                   " s (loading the plugins and the data)";
        if (end.frame_count > 0 && end.frames_done >= end.frame_count)
            return "did not store its result within " + Seconds(end.time_limit_s) +
                   " s of its last frame";
        return "frame " + std::to_string(end.frames_done + 1) +
               " exceeded the per-frame time limit of " + Seconds(end.time_limit_s) + " s";
    }
    const int status = end.wait_status;
    if (WIFSIGNALED(status)) {
        const int signal = WTERMSIG(status);
        if (signal == SIGABRT)
            return WithLastLine(
                "aborted " + Stage(end) + " (signal " + std::to_string(signal) + ")", end);
        return WithLastLine("crashed " + Stage(end) + ": signal " + std::to_string(signal) + " (" +
                                SignalName(signal) + ")",
                            end);
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) != 0)
        return WithLastLine(
            "exited with status " + std::to_string(WEXITSTATUS(status)) + " " + Stage(end), end);
    if (WIFEXITED(status)) return "";
    return "ended with wait status " + std::to_string(status);
}

}  // namespace rgbdbench::harness
