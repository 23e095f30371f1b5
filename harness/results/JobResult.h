// What one job (a tracker variant on a sequence) produced, with everything needed to trace it:
// the exact parameters, the plugin build, the sequence fingerprint.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "metrics/Box.h"

namespace rgbdbench::harness {

constexpr int kJobResultFormatVersion = 1;

struct JobResult {
    // Identity.
    std::string job_key;  // hash of plugin binary, tracker type, parameters, sequence
    std::string experiment;
    std::string variant;
    std::string plugin;
    std::string plugin_version;
    std::string plugin_file;
    std::string plugin_hash;
    std::string tracker_type;
    nlohmann::json parameters;  // effective parameters
    std::string dataset;
    std::string sequence;
    std::string sequence_fingerprint;
    std::string harness_version;
    std::string created_utc;

    // Outcome. A failed job keeps its error and no frames; it is reported, never scored.
    bool ok = false;
    std::string error;

    // Per frame (frame 0 is the initialisation frame: its box is the initial box).
    std::vector<metrics::MaybeBox> boxes;
    std::vector<double> confidence;
    std::vector<double> time_s;  // time_s[0] is init(), the rest update()
    std::map<std::string, std::vector<double>> diagnostics;  // name -> one value per frame

    int FrameCount() const { return static_cast<int>(boxes.size()); }
    double InitTimeSeconds() const { return time_s.empty() ? 0.0 : time_s.front(); }
    double UpdateTimeSeconds() const;  // sum over frames 1..N-1
};

nlohmann::json ToJson(const JobResult& result);
// Throws Error naming `where` for a document that is not a complete job result of this format.
JobResult JobResultFromJson(const nlohmann::json& document, const std::string& where);

}  // namespace rgbdbench::harness
