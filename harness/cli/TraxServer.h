// `rgbdbench trax-server`: one TraX session (protocol version 4, also the legacy initialize of
// versions 1-3) on a pair of file descriptors, serving any tracker plugin to a TraX client such
// as the VOT toolkit. The server says hello (channels, image formats path/memory/buffer, regions
// rectangle/polygon), then on each initialize + frame creates a fresh tracker and initialises it
// on the region's bounds, and on each later frame updates it and replies with its box (an empty
// rectangle when it reports the target absent), its confidence as the "confidence" property and
// its diagnostics as further numeric properties. A client's quit ends the session; a message
// out of place, an undecodable image or a failing tracker ends it with a quit whose
// trax.reason says why.
#pragma once

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "harness/dataset/Sequence.h"
#include "harness/plugin/Plugin.h"
#include "harness/trax/TraxImage.h"

namespace rgbdbench::harness {

struct TraxServerOptions {
    std::shared_ptr<const Plugin> plugin;
    std::string tracker_type;
    std::string parameters_json = "{}";
    // nullopt: the Kinect defaults (kDefaultIntrinsics), scaled to the image width.
    std::optional<Intrinsics> intrinsics;
    std::vector<trax::TraxChannel> channels = {trax::TraxChannel::kColor,
                                               trax::TraxChannel::kDepth};
    int input_fd = 0;
    int output_fd = 1;
};

// Exit codes of a session.
constexpr int kTraxSessionDone = 0;           // the client quit (or closed the input)
constexpr int kTraxSessionTrackerError = 1;   // the tracker or an image failed
constexpr int kTraxSessionProtocolError = 2;  // the client broke the protocol

// Serves one session; log gets one line per problem. Never throws for what the client sends.
int ServeTraxSession(const TraxServerOptions& options, std::ostream& log);

// The intrinsics a frame of this width and height gets when none are given.
Intrinsics DefaultTraxIntrinsics(int width, int height);

}  // namespace rgbdbench::harness
