// TraX images (docs/protocol.rst, "Image formats" and "Image channels"; the reference library's
// image_encode / image_decode): how one channel of a frame travels as one argument.
//   path    "file://<absolute path>" (or a bare path, the legacy form): a PNG or JPEG on disk
//   memory  "image:<width>;<height>;<rgb|gray8|gray16>;<base64 of the rows>": raw pixels, rows
//           top to bottom, rgb as R,G,B bytes, gray16 as little-endian 16-bit values
//   buffer  "data:<image/png|image/jpeg>;<base64 of the file>": an encoded image (the reference
//           library writes no "base64," marker; one is accepted when reading)
//   url     any other URI; not supported here
// The colour channel holds 8-bit colour; the depth channel 16-bit depth in millimetres.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace rgbdbench::trax {

enum class TraxImageFormat { kPath, kUrl, kMemory, kBuffer };
enum class TraxChannel { kColor, kDepth, kIr };

const char* TraxImageFormatName(TraxImageFormat format);
const char* TraxChannelName(TraxChannel channel);

// A hello's "path;memory;" and "color;depth;" lists (';' or ',' separated, empty entries
// skipped), in the order given. Throw TraxProtocolError naming an unknown entry.
std::vector<TraxImageFormat> ParseTraxImageFormats(const std::string& list);
std::vector<TraxChannel> ParseTraxChannels(const std::string& list);
// The same lists written back ("path;memory;buffer;").
std::string FormatTraxImageFormats(const std::vector<TraxImageFormat>& formats);
std::string FormatTraxChannels(const std::vector<TraxChannel>& channels);

// Client side. path: "file://" + the absolute path. image: CV_8UC3 in R,G,B order (rgb),
// CV_8UC1 (gray8) or CV_16UC1 (gray16). BufferImage encodes PNG (lossless, 16-bit kept).
std::string PathImage(const std::filesystem::path& file);
std::string MemoryImage(const cv::Mat& image);
std::string BufferImage(const cv::Mat& image);

// Server side: the image one argument describes, for its channel: colour as CV_8UC3 in
// R,G,B order (gray8 is expanded to three equal channels), depth as CV_16UC1 millimetres.
// Throws TraxProtocolError for text that is no image of a format in accepted, and
// std::runtime_error naming the file for a path that cannot be read or decoded.
cv::Mat DecodeTraxImage(const std::string& text, TraxChannel channel,
                        const std::vector<TraxImageFormat>& accepted);

// Which format an argument uses (by its scheme).
TraxImageFormat TraxImageFormatOf(const std::string& text);

// The file a path image names: "file:///a/b.png", "file:/a/b.png" and "/a/b.png" all give
// "/a/b.png".
std::string TraxImagePath(const std::string& text);

}  // namespace rgbdbench::trax
