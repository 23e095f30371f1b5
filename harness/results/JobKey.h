// The identity of a job's inputs. A stored result is reused only when its key matches: same
// plugin binary, tracker type, canonical parameters and sequence.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "harness/dataset/Sequence.h"

namespace rgbdbench::harness {

// Hash of what determines a tracker's input: frame file names and sizes in order, depth
// encoding, intrinsics, initial box and frame count (not the ground truth, which the tracker
// never sees). Image bytes are not hashed: a file rewritten with the same size is not detected.
std::string SequenceFingerprint(const Sequence& sequence);

// Hash of plugin hash, tracker type, parameters (canonical: sorted keys) and sequence fingerprint.
std::string ComputeJobKey(const std::string& plugin_hash, const std::string& tracker_type,
                          const nlohmann::json& parameters,
                          const std::string& sequence_fingerprint);

}  // namespace rgbdbench::harness
