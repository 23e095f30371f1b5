// TraX images as docs/protocol.rst ("Image formats") and the reference library (image_encode,
// image_decode, base64.c) define them: base64 of RFC 4648, memory images row by row, buffer
// images as encoded files, paths as file:// URIs.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "harness/trax/Base64.h"
#include "harness/trax/TraxImage.h"
#include "harness/trax/TraxMessage.h"

namespace rgbdbench::trax {
namespace {

const std::vector<TraxImageFormat> kAll = {TraxImageFormat::kPath, TraxImageFormat::kMemory,
                                           TraxImageFormat::kBuffer};

bool Same(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() &&
           cv::countNonZero(a.reshape(1) != b.reshape(1)) == 0;
}

cv::Mat Pattern(int type) {
    cv::Mat image(7, 5, type);
    cv::randu(image, 0, type == CV_16UC1 ? 65535 : 255);
    return image;
}

TEST(Base64, MatchesTheTestVectorsOfRfc4648) {
    const std::vector<std::pair<std::string, std::string>> vectors = {{"", ""},
                                                                      {"f", "Zg=="},
                                                                      {"fo", "Zm8="},
                                                                      {"foo", "Zm9v"},
                                                                      {"foob", "Zm9vYg=="},
                                                                      {"fooba", "Zm9vYmE="},
                                                                      {"foobar", "Zm9vYmFy"}};
    for (const auto& [plain, encoded] : vectors) {
        EXPECT_EQ(Base64Encode(plain), encoded);
        EXPECT_EQ(Base64Decode(encoded), plain);
    }
    std::string bytes;
    for (int i = 0; i < 256; ++i) bytes += static_cast<char>(i);
    EXPECT_EQ(Base64Decode(Base64Encode(bytes)), bytes);
}

TEST(Base64, RefusesWhatIsNotPaddedBase64) {
    EXPECT_FALSE(Base64Decode("Zg"));        // unpadded
    EXPECT_FALSE(Base64Decode("Zg=a"));      // data after padding
    EXPECT_FALSE(Base64Decode("Z==="));      // too much padding
    EXPECT_FALSE(Base64Decode("Zm9v!A=="));  // outside the alphabet
    EXPECT_FALSE(Base64Decode("Zg==Zm9v"));  // padding in the middle
}

TEST(TraxImage, MemoryImagesAreRowsOfPixelsInBase64) {
    // 2x1 gray16 holding 1 and 258: little-endian bytes 01 00 02 01.
    cv::Mat depth(1, 2, CV_16UC1);
    depth.at<uint16_t>(0, 0) = 1;
    depth.at<uint16_t>(0, 1) = 258;
    EXPECT_EQ(MemoryImage(depth),
              "image:2;1;gray16;" + Base64Encode(std::string("\x01\x00\x02\x01", 4)));
    // rgb: R,G,B bytes row after row.
    cv::Mat rgb(1, 1, CV_8UC3, cv::Scalar(10, 20, 30));
    EXPECT_EQ(MemoryImage(rgb), "image:1;1;rgb;" + Base64Encode("\x0a\x14\x1e"));
    for (int type : {CV_8UC3, CV_16UC1}) {
        const cv::Mat image = Pattern(type);
        const TraxChannel channel = type == CV_8UC3 ? TraxChannel::kColor : TraxChannel::kDepth;
        EXPECT_TRUE(Same(DecodeTraxImage(MemoryImage(image), channel, kAll), image));
        // A view into a larger image (rows with padding) travels as its own pixels.
        cv::Mat big = Pattern(type);
        const cv::Mat view = big(cv::Rect(1, 1, 3, 4));
        EXPECT_TRUE(Same(DecodeTraxImage(MemoryImage(view), channel, kAll), view));
    }
    // A gray8 colour image becomes three equal channels.
    const cv::Mat grey(2, 2, CV_8UC1, cv::Scalar(77));
    EXPECT_TRUE(Same(DecodeTraxImage(MemoryImage(grey), TraxChannel::kColor, kAll),
                     cv::Mat(2, 2, CV_8UC3, cv::Scalar(77, 77, 77))));
}

TEST(TraxImage, BufferImagesAreLosslessPngs) {
    for (int type : {CV_8UC3, CV_16UC1}) {
        const cv::Mat image = Pattern(type);
        const TraxChannel channel = type == CV_8UC3 ? TraxChannel::kColor : TraxChannel::kDepth;
        const cv::Mat before = image.clone();
        const std::string text = BufferImage(image);
        EXPECT_TRUE(Same(image, before)) << "encoding must leave the caller's pixels alone";
        EXPECT_EQ(text.rfind("data:image/png;", 0), 0u);
        EXPECT_TRUE(Same(DecodeTraxImage(text, channel, kAll), image));
        // The RFC 2397 marker the specification's example shows is accepted too.
        EXPECT_TRUE(Same(DecodeTraxImage("data:image/png;base64," + text.substr(15), channel, kAll),
                         image));
    }
}

TEST(TraxImage, PathImagesAreFileUrisOfAbsolutePaths) {
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / "rgbdbench-trax-image";
    std::filesystem::create_directories(folder);
    const cv::Mat rgb = Pattern(CV_8UC3), depth = Pattern(CV_16UC1);
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    ASSERT_TRUE(cv::imwrite((folder / "c.png").string(), bgr));
    ASSERT_TRUE(cv::imwrite((folder / "d.png").string(), depth));
    const std::string color_text = PathImage(folder / "c.png");
    EXPECT_EQ(color_text, "file://" + (folder / "c.png").string());
    EXPECT_TRUE(Same(DecodeTraxImage(color_text, TraxChannel::kColor, kAll), rgb));
    EXPECT_TRUE(
        Same(DecodeTraxImage(PathImage(folder / "d.png"), TraxChannel::kDepth, kAll), depth));
    // The legacy forms: a bare path, and file: without the authority.
    EXPECT_TRUE(Same(DecodeTraxImage((folder / "c.png").string(), TraxChannel::kColor, kAll), rgb));
    EXPECT_TRUE(Same(
        DecodeTraxImage("file:" + (folder / "c.png").string(), TraxChannel::kColor, kAll), rgb));
    try {
        DecodeTraxImage(PathImage(folder / "missing.png"), TraxChannel::kColor, kAll);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("missing.png: no such file"), std::string::npos)
            << e.what();
    }
    // 8-bit colour where depth is asked for.
    EXPECT_THROW(DecodeTraxImage(color_text, TraxChannel::kDepth, kAll), std::runtime_error);
    std::filesystem::remove_all(folder);
}

std::string DecodeError(const std::string& text, TraxChannel channel = TraxChannel::kColor,
                        const std::vector<TraxImageFormat>& accepted = kAll) {
    try {
        DecodeTraxImage(text, channel, accepted);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

TEST(TraxImage, UndecodableImagesSayWhy) {
    EXPECT_NE(DecodeError("image:2;1;gray16;AAE=").find("2 bytes of data, expected 4"),
              std::string::npos);
    EXPECT_NE(DecodeError("image:2;1;gray12;AAAAAA==").find("unknown pixel format 'gray12'"),
              std::string::npos);
    EXPECT_NE(DecodeError("image:2;x;rgb;AAAA").find("width and height must be integers"),
              std::string::npos);
    EXPECT_NE(DecodeError("image:0;1;rgb;").find("out of range"), std::string::npos);
    EXPECT_NE(DecodeError("image:1;1;rgb;AA!A").find("not valid base64"), std::string::npos);
    EXPECT_NE(DecodeError("image:1;1;rgb").find("is not image:<width>"), std::string::npos);
    EXPECT_NE(DecodeError("data:image/gif;R0lG").find("not image/png or image/jpeg"),
              std::string::npos);
    EXPECT_NE(DecodeError("data:image/png;" + Base64Encode("not a png")).find("cannot decode"),
              std::string::npos);
    EXPECT_NE(DecodeError("http://example.com/a.jpg").find("a url image"), std::string::npos);
    EXPECT_NE(
        DecodeError(MemoryImage(Pattern(CV_8UC3)), TraxChannel::kColor, {TraxImageFormat::kPath})
            .find("a memory image"),
        std::string::npos);
    EXPECT_NE(DecodeError(MemoryImage(Pattern(CV_8UC3)), TraxChannel::kDepth).find("16-bit"),
              std::string::npos);
}

TEST(TraxImage, FormatAndChannelListsAreRead) {
    EXPECT_EQ(ParseTraxImageFormats("path;memory;"),
              (std::vector<TraxImageFormat>{TraxImageFormat::kPath, TraxImageFormat::kMemory}));
    EXPECT_EQ(ParseTraxChannels("color;depth;"),
              (std::vector<TraxChannel>{TraxChannel::kColor, TraxChannel::kDepth}));
    EXPECT_EQ(FormatTraxChannels({TraxChannel::kColor, TraxChannel::kDepth}), "color;depth;");
    EXPECT_THROW(ParseTraxImageFormats("path;jpeg"), TraxProtocolError);
    EXPECT_THROW(ParseTraxChannels("color;thermal"), TraxProtocolError);
    EXPECT_EQ(TraxImageFormatOf("file:///a.png"), TraxImageFormat::kPath);
    EXPECT_EQ(TraxImageFormatOf("/a.png"), TraxImageFormat::kPath);
    EXPECT_EQ(TraxImageFormatOf("image:1;1;rgb;AAAA"), TraxImageFormat::kMemory);
    EXPECT_EQ(TraxImageFormatOf("data:image/png;AAAA"), TraxImageFormat::kBuffer);
    EXPECT_EQ(TraxImageFormatOf("https://x/a.png"), TraxImageFormat::kUrl);
}

}  // namespace
}  // namespace rgbdbench::trax
