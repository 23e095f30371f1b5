#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/dataset/FrameLoader.h"
#include "harness/dataset/FramePrefetcher.h"
#include "harness/dataset/PtbDataset.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;
using testing::SyntheticSequenceSpec;
using testing::TemporaryFolder;

Sequence WriteAndLoad(const TemporaryFolder& dir, SyntheticSequenceSpec spec = {}) {
    return LoadPtbSequence(testing::WritePtbSequence(dir.Path(), spec), {});
}

std::string LoadError(const Sequence& s, int index) {
    try {
        FrameLoader(s).Load(index);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(FrameLoader, DecodesRgbOrderAndMillimetres) {
    TemporaryFolder dir("frames");
    SyntheticSequenceSpec spec;
    const Sequence s = WriteAndLoad(dir, spec);
    const Frame f = FrameLoader(s).Load(0);
    ASSERT_EQ(f.rgb.type(), CV_8UC3);
    ASSERT_EQ(f.depth.type(), CV_16UC1);
    EXPECT_EQ(f.depth.at<uint16_t>(spec.start_y + 1, spec.start_x + 1), 1200);
    EXPECT_EQ(f.depth.at<uint16_t>(2, 2), 3000);
    // The target's checker cells are (B,G,R) = (40,40,200+) on disk: red first in memory.
    const cv::Vec3b pixel = f.rgb.at<cv::Vec3b>(spec.start_y + 1, spec.start_x + 1);
    EXPECT_GE(pixel[0], 200);
    EXPECT_EQ(pixel[2], 40);
}

TEST(FrameLoader, RawPtbDepthRoundTripsThroughBitRotation) {
    TemporaryFolder dir("frames");
    SyntheticSequenceSpec spec;
    spec.raw_ptb_depth = true;
    const Sequence s = WriteAndLoad(dir, spec);
    const Frame f = FrameLoader(s).Load(2);
    EXPECT_EQ(f.depth.at<uint16_t>(spec.start_y + spec.shift_y_px * 2 + 1,
                                   spec.start_x + spec.shift_x_px * 2 + 1),
              1200);
    EXPECT_EQ(f.depth.at<uint16_t>(0, 0), 3000);
    cv::Mat one(1, 1, CV_16UC1, cv::Scalar((1234 << 3) | (1234 >> 13)));
    DecodePtbBitRotatedDepth(one);
    EXPECT_EQ(one.at<uint16_t>(0, 0), 1234);
    cv::Mat high(1, 1, CV_16UC1, cv::Scalar(1));  // low bits 001 become bit 13: 8192 mm
    DecodePtbBitRotatedDepth(high);
    EXPECT_EQ(high.at<uint16_t>(0, 0), 8192);
}

TEST(FrameLoader, CorruptPngIsNamed) {
    TemporaryFolder dir("frames");
    const Sequence s = WriteAndLoad(dir);
    testing::WriteText(s.frames[0].rgb, "\x89PNG\r\n\x1a\n truncated");
    EXPECT_NE(LoadError(s, 0).find("r-0-1.png: cannot decode image"), std::string::npos);
}

TEST(FrameLoader, EightBitDepthIsRefused) {
    TemporaryFolder dir("frames");
    const Sequence s = WriteAndLoad(dir);
    cv::imwrite(s.frames[0].depth.string(), cv::Mat(120, 160, CV_8UC1, cv::Scalar(9)));
    EXPECT_NE(LoadError(s, 0).find("depth must be 16-bit single-channel, found 8-bit"),
              std::string::npos);
}

TEST(FrameLoader, SizeMismatchNamesBothFiles) {
    TemporaryFolder dir("frames");
    const Sequence s = WriteAndLoad(dir);
    cv::imwrite(s.frames[0].depth.string(), cv::Mat(60, 80, CV_16UC1, cv::Scalar(9)));
    const std::string error = LoadError(s, 0);
    EXPECT_NE(error.find("depth is 80x60 but"), std::string::npos) << error;
    EXPECT_NE(error.find("r-0-1.png is 160x120"), std::string::npos) << error;
}

TEST(FramePrefetcher, DeliversFramesInOrderAndRethrowsErrors) {
    TemporaryFolder dir("frames");
    const Sequence s = WriteAndLoad(dir);
    {
        FramePrefetcher frames(s, s.FrameCount(), 3);
        for (int i = 0; i < s.FrameCount(); ++i) EXPECT_EQ(frames.Next().index, i);
        EXPECT_THROW(frames.Next(), Error);
    }
    fs::remove(s.frames[4].depth);
    FramePrefetcher frames(s, s.FrameCount(), 2);
    for (int i = 0; i < 4; ++i) frames.Next();
    EXPECT_THROW(frames.Next(), Error);
}

TEST(FramePrefetcher, StopsCleanlyWhenAbandoned) {
    TemporaryFolder dir("frames");
    const Sequence s = WriteAndLoad(dir);
    FramePrefetcher frames(s, s.FrameCount(), 2);
    frames.Next();  // destructor must not hang with the worker blocked on a full queue
}

}  // namespace
}  // namespace rgbdbench::harness
