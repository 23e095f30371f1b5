// The client side of a TraX session (protocol versions 1 to 4): reads the tracker's hello,
// sends initialize and frame requests and reads its state replies, strictly in the order the
// specification's state machine allows. A reply that is not a well-formed state message, a
// quit, or a hello that asks for what cannot be given ends the session with a TraxProtocolError
// (the tracker's own quit reason, if it gave one, in the message).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "TrackerProcess.h"
#include "harness/trax/TraxImage.h"
#include "harness/trax/TraxMessage.h"
#include "harness/trax/TraxRegion.h"

namespace rgbdbench::trax {

// What the tracker's hello says it takes.
struct TraxCapabilities {
    int version = 1;
    std::string name, identifier;
    std::vector<TraxImageFormat> image_formats;  // default: path
    std::vector<TraxRegionKind> region_formats;  // default: rectangle
    std::vector<TraxChannel> channels;           // default: color
    bool multiobject = false;
};

// Reads a hello message. Throws TraxProtocolError for another message, arguments (a hello has
// none), an unknown format or channel, or a version that is not a positive integer.
TraxCapabilities ParseHello(const TraxMessage& hello);

// What a state reply said.
struct TraxState {
    std::optional<TraxBox> box;  // nullopt: no region (absent)
    std::optional<double> confidence;
    std::vector<std::pair<std::string, double>> numbers;  // the other numeric properties
};

// Reads a state message: one region argument, properties. Throws TraxProtocolError.
TraxState ParseState(const TraxMessage& state);

class TraxClient {
public:
    // Waits up to startup_timeout_s for the hello; Initialize waits that long for its reply,
    // Frame frame_timeout_s (<= 0: no limit). Throws TrackerFailure or TraxProtocolError.
    TraxClient(TrackerProcess& process, double startup_timeout_s, double frame_timeout_s);

    const TraxCapabilities& Capabilities() const { return capabilities_; }

    // Starts (or restarts) tracking: sends the region in the first format the tracker takes
    // (rectangle, else polygon, else mask) with the images (one per channel the hello asked
    // for, in that order) and returns the tracker's reply.
    TraxState Initialize(const std::vector<std::string>& images, const TraxBox& box);
    // Sends a frame and returns the reply. what names it in messages ("frame 12").
    TraxState Frame(const std::vector<std::string>& images, const std::string& what);
    // Tells the tracker to quit (best effort: it may be gone already).
    void Quit();

private:
    TraxState Exchange(const std::vector<TraxMessage>& requests, const std::string& what,
                       double timeout_s);

    TrackerProcess& process_;
    double startup_timeout_s_, frame_timeout_s_;
    TraxCapabilities capabilities_;
    bool initialized_ = false;
};

}  // namespace rgbdbench::trax
