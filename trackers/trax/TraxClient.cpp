#include "TraxClient.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace rgbdbench::trax {

namespace {

std::optional<double> Number(const std::string& text) {
    double value = 0;
    const char* begin = text.data();
    if (!text.empty() && text.front() == '+') ++begin;
    const auto [end, error] = std::from_chars(begin, text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
        !std::isfinite(value))
        return std::nullopt;
    return value;
}

template <class T>
bool Has(const std::vector<T>& list, T item) {
    return std::find(list.begin(), list.end(), item) != list.end();
}

// ": <trax.reason>" of a quit message, or " without giving a reason".
std::string QuitReason(const TraxMessage& quit) {
    const auto reason = quit.Property("trax.reason");
    return reason ? ": " + *reason : std::string(" without giving a reason");
}

// A protocol line that was already waiting before the requests for `what` were sent answers
// nothing: the replies would be out of step with the frames from here on (every box one frame
// late), so the session ends with it named.
[[noreturn]] void RefuseUnasked(const std::string& line, const std::string& what) {
    std::optional<TraxMessage> message;
    try {
        message = ParseTraxLine(line);
    } catch (const TraxProtocolError& e) {
        throw TraxProtocolError("its message before " + what + ": " + e.what());
    }
    if (message && message->type == TraxMessageType::kQuit)
        throw TraxProtocolError("it quit before " + what + QuitReason(*message));
    constexpr size_t kShown = 80;
    throw TraxProtocolError("it sent '" + line.substr(0, kShown) +
                            (line.size() > kShown ? "...'" : "'") + " before " + what +
                            " was sent; a tracker sends one reply per frame");
}

}  // namespace

TraxCapabilities ParseHello(const TraxMessage& hello) {
    if (hello.type != TraxMessageType::kHello)
        throw TraxProtocolError(std::string("expected hello, got ") + TraxMessageName(hello.type));
    if (!hello.arguments.empty())
        throw TraxProtocolError("a hello message has no arguments, this one has " +
                                std::to_string(hello.arguments.size()));
    TraxCapabilities c;
    if (const auto version = hello.Property("trax.version")) {
        const std::optional<double> v = Number(*version);
        if (!v || *v < 1 || std::floor(*v) != *v)
            throw TraxProtocolError("trax.version '" + *version + "' is not a positive integer");
        c.version = static_cast<int>(*v);
    }
    c.name = hello.Property("trax.name").value_or("");
    c.identifier = hello.Property("trax.identifier").value_or("");
    c.image_formats = ParseTraxImageFormats(hello.Property("trax.image").value_or("path"));
    if (c.image_formats.empty()) c.image_formats = {TraxImageFormat::kPath};
    c.region_formats = ParseTraxRegionFormats(hello.Property("trax.region").value_or("rectangle"));
    if (c.region_formats.empty()) c.region_formats = {TraxRegionKind::kRectangle};
    // Channels exist from version 2 on; before, colour only.
    if (c.version >= 2)
        c.channels = ParseTraxChannels(hello.Property("trax.channels").value_or("color"));
    if (c.channels.empty()) c.channels = {TraxChannel::kColor};
    if (c.version >= 4) {
        const std::string multi = hello.Property("trax.multiobject").value_or("0");
        c.multiobject = multi == "1" || multi == "true";
    }
    return c;
}

TraxState ParseState(const TraxMessage& state) {
    if (state.type != TraxMessageType::kState)
        throw TraxProtocolError(std::string("expected a state message, got ") +
                                TraxMessageName(state.type));
    if (state.arguments.size() != 1)
        throw TraxProtocolError("a state message has one argument (the region), this one has " +
                                std::to_string(state.arguments.size()));
    TraxState s;
    s.box = ParseTraxRegion(state.arguments[0]).Bounds();
    for (const auto& [key, value] : state.properties) {
        const std::optional<double> number = Number(value);
        if (key == "confidence") {
            if (!number)
                throw TraxProtocolError("the confidence '" + value + "' is not a finite number");
            s.confidence = number;
        } else if (number && key.rfind("trax.", 0) != 0) {
            s.numbers.emplace_back(key, *number);
        }
    }
    return s;
}

TraxClient::TraxClient(TrackerProcess& process, double startup_timeout_s, double frame_timeout_s)
    : process_(process), startup_timeout_s_(startup_timeout_s), frame_timeout_s_(frame_timeout_s) {
    const TraxMessage hello = process_.ReadMessage(DeadlineIn(startup_timeout_s_), "its hello");
    if (hello.type == TraxMessageType::kQuit)
        throw TraxProtocolError("it quit instead of saying hello" +
                                (hello.Property("trax.reason")
                                     ? ": " + *hello.Property("trax.reason")
                                     : std::string()));
    capabilities_ = ParseHello(hello);
    if (Has(capabilities_.channels, TraxChannel::kIr))
        throw TraxProtocolError(
            "its hello asks for the ir channel, which RGB-D data does not have");
    if (!Has(capabilities_.image_formats, TraxImageFormat::kPath) &&
        !Has(capabilities_.image_formats, TraxImageFormat::kMemory) &&
        !Has(capabilities_.image_formats, TraxImageFormat::kBuffer))
        throw TraxProtocolError("its hello takes images only as " +
                                FormatTraxImageFormats(capabilities_.image_formats) +
                                " (rgbdbench sends path, memory or buffer)");
}

TraxState TraxClient::Initialize(const std::vector<std::string>& images, const TraxBox& box) {
    const auto& regions = capabilities_.region_formats;
    const TraxRegion region = Has(regions, TraxRegionKind::kRectangle) ? RectangleRegion(box)
                              : Has(regions, TraxRegionKind::kPolygon) ? PolygonRegion(box)
                                                                       : MaskRegion(box);
    std::vector<TraxMessage> requests;
    if (capabilities_.version >= 4) {
        // Version 4: initialize carries the object's region only, the frame that follows the
        // images; an empty initialize first drops the objects of an earlier initialization.
        if (initialized_) requests.push_back({TraxMessageType::kInitialize, {}, {}});
        requests.push_back({TraxMessageType::kInitialize, {FormatTraxRegion(region)}, {}});
        requests.push_back({TraxMessageType::kFrame, images, {}});
    } else {
        TraxMessage initialize{TraxMessageType::kInitialize, images, {}};
        initialize.arguments.push_back(FormatTraxRegion(region));
        requests.push_back(std::move(initialize));
    }
    TraxState state = Exchange(requests, "the first frame", startup_timeout_s_);
    initialized_ = true;
    return state;
}

TraxState TraxClient::Frame(const std::vector<std::string>& images, const std::string& what) {
    if (!initialized_) throw std::logic_error("TraxClient::Frame before Initialize");
    return Exchange({{TraxMessageType::kFrame, images, {}}}, what, frame_timeout_s_);
}

TraxState TraxClient::Exchange(const std::vector<TraxMessage>& requests, const std::string& what,
                               double timeout_s) {
    if (const std::optional<std::string> early = process_.TakeWaitingMessage())
        RefuseUnasked(*early, what);
    const Deadline deadline = DeadlineIn(timeout_s);
    std::string text;
    for (const TraxMessage& request : requests) text += FormatTraxMessage(request);
    process_.Write(text, deadline, what);
    const TraxMessage reply = process_.ReadMessage(deadline, "its state for " + what);
    if (reply.type == TraxMessageType::kQuit)
        throw TraxProtocolError("it quit at " + what + QuitReason(reply));
    try {
        return ParseState(reply);
    } catch (const TraxProtocolError& e) {
        throw TraxProtocolError("its reply to " + what + ": " + e.what());
    }
}

void TraxClient::Quit() {
    try {
        process_.Write(FormatTraxMessage({TraxMessageType::kQuit, {}, {}}), DeadlineIn(1.0),
                       "quit");
    } catch (const std::exception&) {
        // Gone already, or not reading: Stop() ends it either way.
    }
}

}  // namespace rgbdbench::trax
