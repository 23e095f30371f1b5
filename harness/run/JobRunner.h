// Running one job: create the tracker, feed it the frames (decoded ahead by a prefetcher), time
// only init() and update(), and collect boxes, confidences, times and diagnostics.
#pragma once

#include <functional>

#include "harness/results/JobResult.h"
#include "harness/run/Job.h"

namespace rgbdbench::harness {

// Never throws for a failure of the tracker or the data: the result is then !ok with the error.
// on_frame is called after every frame (for progress).
JobResult RunJob(const Job& job, int read_ahead_frames, const std::function<void()>& on_frame);

}  // namespace rgbdbench::harness
