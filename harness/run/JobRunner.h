// Running one job: create the tracker, feed it the frames (decoded ahead by a prefetcher), time
// only init() and update(), and collect boxes, confidences, times and diagnostics.
#pragma once

#include <functional>

#include "harness/results/JobResult.h"
#include "harness/run/Job.h"

namespace rgbdbench::harness {

// A result carrying the job's identity (key, variant, plugin build, parameters, sequence) and no
// outcome yet: RunJob fills in the frames, an isolated run's parent the reason its child died.
JobResult JobResultFor(const Job& job);

// Never throws for a failure of the tracker or the data: the result is then !ok with the error.
// on_frame is called after every frame (for progress).
JobResult RunJob(const Job& job, int read_ahead_frames, const std::function<void()>& on_frame);

}  // namespace rgbdbench::harness
