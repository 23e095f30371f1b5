// This thread's CPU time: per-frame costs that other processes on a shared machine do not
// inflate (wall-clock fps there depend on the load average).
#pragma once

#include <ctime>

namespace rgbdbench::tools {

inline double ThreadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

}  // namespace rgbdbench::tools
