// Tracker results as the VOT toolkit stores them (vot/tracker/results.py, vot/region/io.py):
//   <tracker>/<experiment>/<seq>/<seq>_001.txt     one region per frame (text), or
//   <tracker>/<experiment>/<seq>/<seq>_001.bin     the same, binary (the toolkit's default)
//   <tracker>/<experiment>/<seq>/<seq>_001_confidence.value   one number per frame (empty = none)
// <experiment> is e.g. "longterm", "rgbd-unsupervised" or "baseline"; frame 1 holds the
// initialisation code 1, frames the tracker did not track (a baseline run's failure 2 and the
// frames skipped after it, 0) hold special codes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::harness {

// The first repetition's trajectory file of `sequence` under `tracker_folder`: in
// <tracker_folder>/<sequence>/ or in <tracker_folder>/<experiment>/<sequence>/ for the one
// experiment folder that has it (`experiment` non-empty: that one only). nullopt when there is
// none; throws Error naming them when several experiments have one and none was chosen.
std::optional<std::filesystem::path> FindVotTrajectory(const std::filesystem::path& tracker_folder,
                                                       const std::string& sequence,
                                                       const std::string& experiment);

struct VotTrajectory {
    std::vector<metrics::MaybeBox> boxes;
    std::vector<double> confidence;
    int repetitions = 1;  // <seq>_NNN files found; only _001 is read
};

// Reads a trajectory (.txt or .bin) and its confidence file as our results: the initialisation
// code on frame 1 becomes `initial_box` with confidence 1 (as our own runs record it); other
// special codes, and regions without area, are reported absences; polygons and masks count by
// their bounds. Confidence: the .value file's numbers, 0 for an empty line or without the file
// (the toolkit's default). Throws Error naming the file (and line or byte offset) for a
// malformed trajectory or a confidence file of another length.
VotTrajectory ReadVotTrajectory(const std::filesystem::path& file, const metrics::Box& initial_box);

}  // namespace rgbdbench::harness
