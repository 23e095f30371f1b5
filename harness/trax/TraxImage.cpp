#include "harness/trax/TraxImage.h"

#include <algorithm>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "harness/trax/Base64.h"
#include "harness/trax/TraxMessage.h"

namespace rgbdbench::trax {

namespace {

std::vector<std::string> SplitList(const std::string& list) {
    std::vector<std::string> items;
    std::string item;
    for (size_t i = 0; i <= list.size(); ++i) {
        if (i < list.size() && list[i] != ';' && list[i] != ',' && list[i] != ' ') {
            item += list[i];
        } else if (!item.empty()) {
            items.push_back(item);
            item.clear();
        }
    }
    return items;
}

// The URI scheme ("file", "image", "data", ...), or "" for a bare path. As the reference
// library: up to 16 characters a-z + . - before a ':'.
std::string SchemeOf(const std::string& text) {
    for (size_t i = 0; i < text.size() && i <= 16; ++i) {
        const char c = text[i];
        if ((c >= 'a' && c <= 'z') || c == '+' || c == '.' || c == '-') continue;
        return c == ':' && i > 0 ? text.substr(0, i) : "";
    }
    return "";
}

bool LittleEndianHost() {
    const uint16_t probe = 1;
    uint8_t first = 0;
    std::memcpy(&first, &probe, 1);
    return first == 1;
}

std::string Shorten(const std::string& text) {
    return text.size() > 60 ? text.substr(0, 60) + "..." : text;
}

cv::Mat ToColor(const cv::Mat& decoded_bgr_or_gray, const std::string& what) {
    cv::Mat rgb;
    if (decoded_bgr_or_gray.depth() != CV_8U)
        throw std::runtime_error(what + ": the colour channel must be 8-bit");
    if (decoded_bgr_or_gray.channels() == 3)
        cv::cvtColor(decoded_bgr_or_gray, rgb, cv::COLOR_BGR2RGB);
    else if (decoded_bgr_or_gray.channels() == 1)
        cv::cvtColor(decoded_bgr_or_gray, rgb, cv::COLOR_GRAY2RGB);
    else throw std::runtime_error(what + ": the colour channel must have 1 or 3 channels");
    return rgb;
}

cv::Mat ToDepth(const cv::Mat& decoded, const std::string& what) {
    if (decoded.type() != CV_16UC1)
        throw std::runtime_error(what +
                                 ": depth must be a 16-bit single-channel image (millimetres)");
    return decoded;
}

cv::Mat DecodeFile(const std::string& path, TraxChannel channel) {
    cv::Mat image;
    try {
        image = cv::imread(
            path, channel == TraxChannel::kDepth ? cv::IMREAD_UNCHANGED : cv::IMREAD_COLOR);
    } catch (const cv::Exception& e) {
        throw std::runtime_error(path + ": cannot decode image: " + e.what());
    }
    if (image.empty())
        throw std::runtime_error(path + (std::filesystem::exists(path)
                                             ? ": cannot decode image (not a PNG or JPEG?)"
                                             : ": no such file"));
    // imread with IMREAD_COLOR gives B,G,R.
    return channel == TraxChannel::kDepth ? ToDepth(image, path) : ToColor(image, path);
}

cv::Mat DecodeMemory(const std::string& text) {
    // image:<w>;<h>;<format>;<base64>
    const std::string_view body = std::string_view(text).substr(6);
    const size_t a = body.find(';'), b = a == std::string::npos ? a : body.find(';', a + 1),
                 c = b == std::string::npos ? b : body.find(';', b + 1);
    if (c == std::string::npos)
        throw TraxProtocolError("memory image '" + Shorten(text) +
                                "' is not image:<width>;<height>;<format>;<data>");
    int width = 0, height = 0;
    try {
        size_t used = 0;
        width = std::stoi(std::string(body.substr(0, a)), &used);
        if (used != a) throw std::invalid_argument("w");
        height = std::stoi(std::string(body.substr(a + 1, b - a - 1)), &used);
        if (used != b - a - 1) throw std::invalid_argument("h");
    } catch (const std::exception&) {
        throw TraxProtocolError("memory image '" + Shorten(text) +
                                "': width and height must be integers");
    }
    if (width < 1 || height < 1 || static_cast<long long>(width) * height > (1LL << 28))
        throw TraxProtocolError("memory image '" + Shorten(text) + "': size " +
                                std::to_string(width) + "x" + std::to_string(height) +
                                " out of range");
    const std::string format(body.substr(b + 1, c - b - 1));
    int type;
    if (format == "rgb") type = CV_8UC3;
    else if (format == "gray8") type = CV_8UC1;
    else if (format == "gray16") type = CV_16UC1;
    else
        throw TraxProtocolError("memory image: unknown pixel format '" + format +
                                "' (rgb, gray8, gray16)");
    const std::optional<std::string> bytes = Base64Decode(body.substr(c + 1));
    if (!bytes)
        throw TraxProtocolError("memory image " + std::to_string(width) + "x" +
                                std::to_string(height) + " " + format +
                                ": the data is not valid base64");
    cv::Mat image(height, width, type);
    const size_t expected = image.total() * image.elemSize();
    if (bytes->size() != expected)
        throw TraxProtocolError("memory image " + std::to_string(width) + "x" +
                                std::to_string(height) + " " + format + ": " +
                                std::to_string(bytes->size()) + " bytes of data, expected " +
                                std::to_string(expected));
    std::memcpy(image.data, bytes->data(), expected);
    if (type == CV_16UC1 && !LittleEndianHost())
        for (auto it = image.begin<uint16_t>(); it != image.end<uint16_t>(); ++it)
            *it = static_cast<uint16_t>((*it >> 8) | (*it << 8));
    return image;
}

cv::Mat DecodeBuffer(const std::string& text, TraxChannel channel) {
    // data:<mime>;<base64>, also data:<mime>;base64,<base64> (RFC 2397)
    const size_t semicolon = text.find(';');
    if (semicolon == std::string::npos)
        throw TraxProtocolError("buffer image '" + Shorten(text) + "' is not data:<type>;<data>");
    const std::string mime = text.substr(5, semicolon - 5);
    if (mime != "image/png" && mime != "image/jpeg")
        throw TraxProtocolError("buffer image: type '" + mime + "' is not image/png or image/jpeg");
    std::string_view data = std::string_view(text).substr(semicolon + 1);
    for (std::string_view marker : {"base64,", "base64;"})
        if (data.substr(0, marker.size()) == marker) data.remove_prefix(marker.size());
    const std::optional<std::string> bytes = Base64Decode(data);
    if (!bytes)
        throw TraxProtocolError("buffer image (" + mime + "): the data is not valid base64");
    const cv::Mat encoded(1, static_cast<int>(bytes->size()), CV_8UC1,
                          const_cast<char*>(bytes->data()));
    cv::Mat image;
    try {
        image = cv::imdecode(
            encoded, channel == TraxChannel::kDepth ? cv::IMREAD_UNCHANGED : cv::IMREAD_COLOR);
    } catch (const cv::Exception& e) {
        throw TraxProtocolError("buffer image (" + mime + "): cannot decode: " + e.what());
    }
    if (image.empty()) throw TraxProtocolError("buffer image (" + mime + "): cannot decode");
    return channel == TraxChannel::kDepth ? ToDepth(image, "buffer image")
                                          : ToColor(image, "buffer image");
}

}  // namespace

const char* TraxImageFormatName(TraxImageFormat format) {
    switch (format) {
        case TraxImageFormat::kPath: return "path";
        case TraxImageFormat::kUrl: return "url";
        case TraxImageFormat::kMemory: return "memory";
        case TraxImageFormat::kBuffer: return "buffer";
    }
    return "?";
}

const char* TraxChannelName(TraxChannel channel) {
    switch (channel) {
        case TraxChannel::kColor: return "color";
        case TraxChannel::kDepth: return "depth";
        case TraxChannel::kIr: return "ir";
    }
    return "?";
}

std::vector<TraxImageFormat> ParseTraxImageFormats(const std::string& list) {
    std::vector<TraxImageFormat> formats;
    for (const std::string& item : SplitList(list)) {
        if (item == "path") formats.push_back(TraxImageFormat::kPath);
        else if (item == "url") formats.push_back(TraxImageFormat::kUrl);
        else if (item == "memory") formats.push_back(TraxImageFormat::kMemory);
        else if (item == "buffer") formats.push_back(TraxImageFormat::kBuffer);
        else
            throw TraxProtocolError("unknown image format '" + item +
                                    "' in trax.image (path, url, memory, buffer)");
    }
    return formats;
}

std::vector<TraxChannel> ParseTraxChannels(const std::string& list) {
    std::vector<TraxChannel> channels;
    for (const std::string& item : SplitList(list)) {
        TraxChannel channel;
        if (item == "color") channel = TraxChannel::kColor;
        else if (item == "depth") channel = TraxChannel::kDepth;
        else if (item == "ir") channel = TraxChannel::kIr;
        else
            throw TraxProtocolError("unknown channel '" + item +
                                    "' in trax.channels (color, depth, ir)");
        if (std::find(channels.begin(), channels.end(), channel) == channels.end())
            channels.push_back(channel);
    }
    return channels;
}

std::string FormatTraxImageFormats(const std::vector<TraxImageFormat>& formats) {
    std::string out;
    for (TraxImageFormat f : formats) out += std::string(TraxImageFormatName(f)) + ";";
    return out;
}

std::string FormatTraxChannels(const std::vector<TraxChannel>& channels) {
    std::string out;
    for (TraxChannel c : channels) out += std::string(TraxChannelName(c)) + ";";
    return out;
}

std::string PathImage(const std::filesystem::path& file) {
    return "file://" + std::filesystem::absolute(file).lexically_normal().string();
}

std::string MemoryImage(const cv::Mat& image) {
    const char* format = image.type() == CV_8UC3    ? "rgb"
                         : image.type() == CV_8UC1  ? "gray8"
                         : image.type() == CV_16UC1 ? "gray16"
                                                    : nullptr;
    if (format == nullptr)
        throw std::invalid_argument("MemoryImage: not an 8-bit RGB, 8-bit or 16-bit grey image");
    std::string rows;
    const size_t row_bytes = static_cast<size_t>(image.cols) * image.elemSize();
    rows.resize(row_bytes * static_cast<size_t>(image.rows));
    for (int y = 0; y < image.rows; ++y)
        std::memcpy(&rows[static_cast<size_t>(y) * row_bytes], image.ptr(y), row_bytes);
    if (image.type() == CV_16UC1 && !LittleEndianHost())
        for (size_t i = 0; i + 1 < rows.size(); i += 2) std::swap(rows[i], rows[i + 1]);
    return "image:" + std::to_string(image.cols) + ";" + std::to_string(image.rows) + ";" + format +
           ";" + Base64Encode(rows);
}

std::string BufferImage(const cv::Mat& image) {
    cv::Mat writable;  // a new buffer: the image is the caller's, never to be touched
    if (image.type() == CV_8UC3)
        cv::cvtColor(image, writable, cv::COLOR_RGB2BGR);  // imencode wants B,G,R
    else writable = image;
    std::vector<uchar> png;
    // Fastest zlib level: the point is to cross a pipe, not to store.
    if (!cv::imencode(".png", writable, png, {cv::IMWRITE_PNG_COMPRESSION, 1}))
        throw std::runtime_error("cannot encode the image as PNG");
    return "data:image/png;" +
           Base64Encode(std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

TraxImageFormat TraxImageFormatOf(const std::string& text) {
    const std::string scheme = SchemeOf(text);
    if (scheme.empty() || scheme == "file") return TraxImageFormat::kPath;
    if (scheme == "image") return TraxImageFormat::kMemory;
    if (scheme == "data") return TraxImageFormat::kBuffer;
    return TraxImageFormat::kUrl;
}

std::string TraxImagePath(const std::string& text) {
    if (text.rfind("file://", 0) == 0) return text.substr(7);
    if (text.rfind("file:", 0) == 0) return text.substr(5);
    return text;
}

cv::Mat DecodeTraxImage(const std::string& text, TraxChannel channel,
                        const std::vector<TraxImageFormat>& accepted) {
    if (channel == TraxChannel::kIr) throw TraxProtocolError("the ir channel is not supported");
    const TraxImageFormat format = TraxImageFormatOf(text);
    if (std::find(accepted.begin(), accepted.end(), format) == accepted.end())
        throw TraxProtocolError(std::string("a ") + TraxImageFormatName(format) + " image ('" +
                                Shorten(text) + "') where this server takes " +
                                FormatTraxImageFormats(accepted));
    switch (format) {
        case TraxImageFormat::kPath: {
            const std::string path = TraxImagePath(text);
            if (path.empty()) throw TraxProtocolError("an empty image path");
            return DecodeFile(path, channel);
        }
        case TraxImageFormat::kMemory: {
            cv::Mat image = DecodeMemory(text);
            if (channel == TraxChannel::kDepth) return ToDepth(image, "memory image");
            if (image.type() == CV_8UC1) return ToColor(image, "memory image");
            if (image.type() != CV_8UC3)
                throw std::runtime_error("memory image: the colour channel must be rgb or gray8");
            return image;
        }
        case TraxImageFormat::kBuffer: return DecodeBuffer(text, channel);
        case TraxImageFormat::kUrl: break;
    }
    throw TraxProtocolError("url images ('" + Shorten(text) + "') are not supported");
}

}  // namespace rgbdbench::trax
