#include "harness/cli/TraxServer.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "harness/dataset/DatasetOptions.h"
#include "harness/dataset/Frame.h"
#include "harness/plugin/TrackerInstance.h"
#include "harness/trax/TraxMessage.h"
#include "harness/trax/TraxRegion.h"

#include <rgbdbench/version.h>

namespace rgbdbench::harness {

namespace {

using trax::TraxMessage;
using trax::TraxMessageType;
using trax::TraxProtocolError;

// A failure of the tracker or of the data it was given (not the client's protocol).
class TrackerError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Session {
public:
    Session(const TraxServerOptions& options, std::ostream& log) : options_(options), log_(log) {}

    int Run() {
        try {
            SendHello();
            while (true) {
                std::optional<TraxMessage> message = Receive();
                if (!message) {
                    log_ << "trax-server: the client closed the connection without quit\n";
                    return kTraxSessionDone;
                }
                if (message->type == TraxMessageType::kQuit) return kTraxSessionDone;
                Handle(*message);
            }
        } catch (const TraxProtocolError& e) {
            return End(kTraxSessionProtocolError, std::string("protocol error: ") + e.what());
        } catch (const std::exception& e) {
            return End(kTraxSessionTrackerError, e.what());
        }
    }

private:
    int End(int code, const std::string& reason) {
        log_ << "trax-server: " << reason << "\n";
        TraxMessage quit{TraxMessageType::kQuit, {}, {}};
        quit.Set("trax.reason", reason);
        try {
            Send(quit);
        } catch (const std::exception&) {
            // The client is gone: nothing to tell.
        }
        return code;
    }

    void SendHello() {
        TraxMessage hello{TraxMessageType::kHello, {}, {}};
        hello.Set("trax.version", std::to_string(trax::kTraxVersion));
        hello.Set("trax.name", options_.plugin->Name() + "/" + options_.tracker_type);
        hello.Set("trax.identifier", options_.plugin->Name() + " " + options_.plugin->Version() +
                                         " (" + options_.plugin->BinaryHash() + "), rgbdbench " +
                                         std::string(kVersion));
        hello.Set("trax.image", "path;memory;buffer;");
        hello.Set("trax.region", "rectangle;polygon;");
        hello.Set("trax.channels", trax::FormatTraxChannels(options_.channels));
        hello.Set("trax.multiobject", "0");
        Send(hello);
    }

    void Send(const TraxMessage& message) {
        const std::string text = trax::FormatTraxMessage(message);
        for (size_t sent = 0; sent < text.size();) {
            const ssize_t n = write(options_.output_fd, text.data() + sent, text.size() - sent);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0)
                throw std::runtime_error(std::string("cannot write to the client: ") +
                                         std::strerror(errno));
            sent += static_cast<size_t>(n);
        }
    }

    // The next message, or nullopt at the end of the input. Lines without the prefix are
    // skipped, as the protocol says.
    std::optional<TraxMessage> Receive() {
        while (true) {
            while (std::optional<std::string> line = input_.NextLine())
                if (std::optional<TraxMessage> message = trax::ParseTraxLine(*line)) return message;
            char buffer[65536];
            const ssize_t n = read(options_.input_fd, buffer, sizeof buffer);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0)
                throw std::runtime_error(std::string("cannot read from the client: ") +
                                         std::strerror(errno));
            if (n == 0) {
                const std::string rest = input_.TakeRest();
                if (std::optional<TraxMessage> message = trax::ParseTraxLine(rest)) return message;
                return std::nullopt;
            }
            input_.Append(buffer, static_cast<size_t>(n));
        }
    }

    void Handle(const TraxMessage& message) {
        const size_t channels = options_.channels.size();
        switch (message.type) {
            case TraxMessageType::kInitialize:
                if (message.arguments.empty()) {  // version 4: forget the objects so far
                    pending_region_.reset();
                    return;
                }
                if (message.arguments.size() == 1) {
                    if (pending_region_)
                        throw TraxProtocolError("a second object in one initialization; this "
                                                "server tracks one object (trax.multiobject 0)");
                    InitialBox(message.arguments[0]);  // refused now, not at the frame
                    pending_region_ = message.arguments[0];
                    return;
                }
                if (message.arguments.size() == channels + 1) {  // versions 1-3: images, region
                    const std::vector<std::string> images(message.arguments.begin(),
                                                          message.arguments.end() - 1);
                    Start(images, message.arguments.back());
                    return;
                }
                throw TraxProtocolError("initialize with " +
                                        std::to_string(message.arguments.size()) +
                                        " arguments; expected 1 (the region; version 4) or " +
                                        std::to_string(channels + 1) + " (" +
                                        std::to_string(channels) + " images and the region)");
            case TraxMessageType::kFrame:
                if (message.arguments.size() != channels)
                    throw TraxProtocolError(
                        "frame with " + std::to_string(message.arguments.size()) +
                        " images; the hello asked for " + std::to_string(channels) + " (" +
                        trax::FormatTraxChannels(options_.channels) + ")");
                if (pending_region_) {
                    const std::string region = *pending_region_;
                    pending_region_.reset();
                    Start(message.arguments, region);
                    return;
                }
                if (!tracker_) throw TraxProtocolError("frame before initialize");
                Track(message.arguments);
                return;
            case TraxMessageType::kHello:
            case TraxMessageType::kState:
                throw TraxProtocolError(std::string("a client does not send ") +
                                        trax::TraxMessageName(message.type) + " messages");
            case TraxMessageType::kQuit: return;
        }
    }

    Frame Decode(const std::vector<std::string>& images) {
        Frame frame;
        frame.index = frame_index_;
        for (size_t i = 0; i < images.size(); ++i) {
            const trax::TraxChannel channel = options_.channels[i];
            cv::Mat image;
            try {
                image = trax::DecodeTraxImage(images[i], channel, kFormats);
            } catch (const TraxProtocolError&) {
                throw;
            } catch (const std::exception& e) {
                throw TrackerError(std::string(trax::TraxChannelName(channel)) +
                                   " image of frame " + std::to_string(frame_index_ + 1) + ": " +
                                   e.what());
            }
            // A path image names its file: the plugin may use it (a TraX client plugin would).
            std::filesystem::path file;
            if (trax::TraxImageFormatOf(images[i]) == trax::TraxImageFormat::kPath)
                file = trax::TraxImagePath(images[i]);
            if (channel == trax::TraxChannel::kColor) {
                frame.rgb = image;
                frame.paths.rgb = file;
            } else if (channel == trax::TraxChannel::kDepth) {
                frame.depth = image;
                frame.paths.depth = file;
            }
        }
        if (frame.rgb.empty())
            throw TrackerError("the session has no colour channel; trackers need colour");
        if (!frame.depth.empty() && frame.depth.size() != frame.rgb.size())
            throw TrackerError("frame " + std::to_string(frame_index_ + 1) + ": depth is " +
                               std::to_string(frame.depth.cols) + "x" +
                               std::to_string(frame.depth.rows) + " but colour is " +
                               std::to_string(frame.rgb.cols) + "x" +
                               std::to_string(frame.rgb.rows));
        return frame;
    }

    Intrinsics IntrinsicsFor(const Frame& frame) {
        if (options_.intrinsics) return *options_.intrinsics;
        if (!said_intrinsics_) {
            const Intrinsics k = DefaultTraxIntrinsics(frame.rgb.cols, frame.rgb.rows);
            log_ << "trax-server: no --intrinsics given; using fx=fy=" << k.fx << ", cx=" << k.cx
                 << ", cy=" << k.cy << " (Kinect, scaled to " << frame.rgb.cols << " px wide)\n";
            said_intrinsics_ = true;
        }
        return DefaultTraxIntrinsics(frame.rgb.cols, frame.rgb.rows);
    }

    // The bounds of an initialize's region. Throws TraxProtocolError.
    static trax::TraxBox InitialBox(const std::string& region_text) {
        const std::optional<trax::TraxBox> box = trax::ParseTraxRegion(region_text).Bounds();
        if (!box)
            throw TraxProtocolError("initialize with region '" + region_text +
                                    "', which has no area: there is nothing to track");
        return *box;
    }

    void Start(const std::vector<std::string>& images, const std::string& region_text) {
        const trax::TraxBox box = InitialBox(region_text);
        frame_index_ = 0;
        const Frame frame = Decode(images);
        tracker_.reset();
        try {
            tracker_ = std::make_unique<TrackerInstance>(options_.plugin, options_.tracker_type,
                                                         options_.parameters_json);
            tracker_->Init(frame, IntrinsicsFor(frame), metrics::Box{box.x, box.y, box.w, box.h});
        } catch (const std::exception& e) {
            tracker_.reset();
            throw TrackerError(e.what());
        }
        TraxMessage state{
            TraxMessageType::kState, {trax::FormatTraxRegion(trax::RectangleRegion(box))}, {}};
        state.Set("confidence", "1");
        Send(state);
        ++frame_index_;
    }

    void Track(const std::vector<std::string>& images) {
        const Frame frame = Decode(images);
        TrackerOutput output;
        try {
            output = tracker_->Update(frame, IntrinsicsFor(frame));
        } catch (const std::exception& e) {
            throw TrackerError(e.what());
        }
        const trax::TraxBox box =
            output.box ? trax::TraxBox{output.box->x, output.box->y, output.box->w, output.box->h}
                       : trax::TraxBox{0, 0, 0, 0};  // no area: absent
        TraxMessage state{
            TraxMessageType::kState, {trax::FormatTraxRegion(trax::RectangleRegion(box))}, {}};
        state.Set("confidence", trax::ExactNumber(output.confidence));
        for (const auto& [name, value] : output.diagnostics) {
            std::string key;
            for (char c : name)
                key +=
                    (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_') ? c : '_';
            if (key.size() > 64) key.resize(64);
            if (!trax::IsValidTraxKey(key) || key == "confidence" || key.rfind("trax.", 0) == 0)
                continue;
            state.Set(key, trax::ExactNumber(value));
        }
        Send(state);
        ++frame_index_;
    }

    inline static const std::vector<trax::TraxImageFormat> kFormats = {
        trax::TraxImageFormat::kPath, trax::TraxImageFormat::kMemory,
        trax::TraxImageFormat::kBuffer};

    const TraxServerOptions& options_;
    std::ostream& log_;
    trax::LineBuffer input_;
    std::optional<std::string> pending_region_;
    std::unique_ptr<TrackerInstance> tracker_;
    int frame_index_ = 0;
    bool said_intrinsics_ = false;
};

}  // namespace

Intrinsics DefaultTraxIntrinsics(int width, int height) {
    const double scale = width / 640.0;  // the same field of view at another resolution
    return {kDefaultIntrinsics.fx * scale, kDefaultIntrinsics.fy * scale, width / 2.0,
            height / 2.0};
}

int ServeTraxSession(const TraxServerOptions& options, std::ostream& log) {
    return Session(options, log).Run();
}

}  // namespace rgbdbench::harness
