#include "TraxTracker.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <stdexcept>

namespace rgbdbench::trax {

namespace {

template <class T>
bool Has(const std::vector<T>& list, T item) {
    return std::find(list.begin(), list.end(), item) != list.end();
}

cv::Mat RgbOf(const RgbdbenchFrame& f) {
    if (f.rgb == nullptr) throw std::runtime_error("the frame has no colour image");
    return cv::Mat(f.height, f.width, CV_8UC3, const_cast<uint8_t*>(f.rgb),
                   static_cast<size_t>(f.rgb_stride_bytes));
}

cv::Mat DepthOf(const RgbdbenchFrame& f) {
    if (f.depth == nullptr)
        throw std::runtime_error(
            "the tracker asks for the depth channel, but this sequence has no depth");
    return cv::Mat(f.height, f.width, CV_16UC1, const_cast<uint16_t*>(f.depth),
                   static_cast<size_t>(f.depth_stride_bytes));
}

std::string Indented(const std::string& tail) {
    if (tail.empty()) return "";
    std::string out = "; the tracker's last output:";
    size_t start = 0;
    while (start <= tail.size()) {
        const size_t end = std::min(tail.find('\n', start), tail.size());
        out += "\n    " + tail.substr(start, end - start);
        start = end + 1;
    }
    return out;
}

}  // namespace

TraxTracker::TraxTracker(const std::string& parameters_json)
    : parameters_(ParseTraxParameters(parameters_json)) {}

TraxTracker::~TraxTracker() { Close(); }

void TraxTracker::Close() {
    if (client_) client_->Quit();
    client_.reset();
    if (process_) process_->Stop(2.0);
    process_.reset();
}

void TraxTracker::Fail(const std::string& step, const std::exception& e) {
    std::string tail;
    if (const auto* failure = dynamic_cast<const TrackerFailure*>(&e)) tail = failure->Tail();
    else if (process_) tail = process_->Tail();
    const bool protocol = dynamic_cast<const TraxProtocolError*>(&e) != nullptr;
    const std::string program = parameters_.command.front();
    std::string message = "TraX tracker '" + program + "' " + step + ": " +
                          (protocol ? "protocol error: " : "") + e.what();
    if (process_) {
        // End it now, so the tail also holds what it wrote while going down. The tail read
        // after Stop is never older than the one at the failure; at its size limit it may be
        // shorter, the newest lines having replaced longer old ones.
        process_->Stop(protocol ? 0.5 : 0.0);
        tail = process_->Tail();
    }
    client_.reset();
    process_.reset();
    throw std::runtime_error(message + Indented(tail));
}

TraxImageFormat TraxTracker::ChooseFormat(TraxChannel channel, const RgbdbenchFrame& frame) const {
    const auto& offered = client_->Capabilities().image_formats;
    const bool has_file = channel == TraxChannel::kColor
                              ? frame.rgb_path != nullptr
                              : frame.depth_path != nullptr &&
                                    frame.depth_file_encoding == RGBDBENCH_DEPTH_FILE_MILLIMETRES;
    const std::string& wanted = parameters_.image_format;
    if (wanted != "auto") {
        const TraxImageFormat format = wanted == "path"     ? TraxImageFormat::kPath
                                       : wanted == "memory" ? TraxImageFormat::kMemory
                                                            : TraxImageFormat::kBuffer;
        if (!Has(offered, format))
            throw std::runtime_error("image_format is \"" + wanted + "\" but the tracker takes " +
                                     FormatTraxImageFormats(offered));
        if (format == TraxImageFormat::kPath && !has_file)
            throw std::runtime_error(
                std::string("image_format is \"path\" but the ") + TraxChannelName(channel) +
                " image has no file that holds it as TraX means it" +
                (channel == TraxChannel::kDepth ? " (16-bit millimetres; this depth file is PTB "
                                                  "bit-rotated or missing)"
                                                : ""));
        return format;
    }
    if (has_file && Has(offered, TraxImageFormat::kPath)) return TraxImageFormat::kPath;
    if (Has(offered, TraxImageFormat::kMemory)) return TraxImageFormat::kMemory;
    if (Has(offered, TraxImageFormat::kBuffer)) return TraxImageFormat::kBuffer;
    throw std::runtime_error(std::string("the tracker takes images only as ") +
                             FormatTraxImageFormats(offered) + " and the " +
                             TraxChannelName(channel) + " image has no file it could be sent as");
}

std::vector<std::string> TraxTracker::Images(const RgbdbenchFrame& frame) {
    std::vector<std::string> images;
    for (TraxChannel channel : client_->Capabilities().channels) {
        const TraxImageFormat format = ChooseFormat(channel, frame);
        const bool depth = channel == TraxChannel::kDepth;
        switch (format) {
            case TraxImageFormat::kPath:
                images.push_back(PathImage(depth ? frame.depth_path : frame.rgb_path));
                break;
            case TraxImageFormat::kMemory:
                images.push_back(MemoryImage(depth ? DepthOf(frame) : RgbOf(frame)));
                break;
            default: images.push_back(BufferImage(depth ? DepthOf(frame) : RgbOf(frame))); break;
        }
    }
    return images;
}

rgbdbench::TrackResult TraxTracker::ToResult(const TraxState& state) const {
    rgbdbench::TrackResult result;
    result.present = state.box.has_value();
    if (state.box) result.box = {state.box->x, state.box->y, state.box->w, state.box->h};
    result.confidence = state.confidence ? *state.confidence : (result.present ? 1.0 : 0.0);
    result.diagnostics = state.numbers;
    return result;
}

void TraxTracker::Init(const RgbdbenchFrame& frame, const RgbdbenchBox& box) {
    Close();  // a second init starts a fresh process
    try {
        process_ = std::make_unique<TrackerProcess>(TrackerCommand{
            parameters_.command, parameters_.environment, parameters_.working_directory});
    } catch (const std::exception& e) {
        Fail("could not be started", e);
    }
    try {
        client_ = std::make_unique<TraxClient>(*process_, parameters_.startup_timeout_s,
                                               parameters_.timeout_s);
    } catch (const std::exception& e) {
        Fail("did not start a TraX session", e);
    }
    try {
        client_->Initialize(Images(frame), {box.x, box.y, box.w, box.h});
    } catch (const std::exception& e) {
        Fail("failed at initialization (frame " + std::to_string(frame.frame_index + 1) + ")", e);
    }
}

rgbdbench::TrackResult TraxTracker::Update(const RgbdbenchFrame& frame) {
    if (!client_) throw std::logic_error("update without a successful init");
    const std::string what = "frame " + std::to_string(frame.frame_index + 1);
    try {
        return ToResult(client_->Frame(Images(frame), what));
    } catch (const std::exception& e) {
        Fail("failed at " + what, e);
    }
}

}  // namespace rgbdbench::trax
