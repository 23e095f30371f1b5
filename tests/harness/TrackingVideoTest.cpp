// `rgbdbench show --video`: every frame, RGB beside depth, the boxes and a legend that wraps.
#include "harness/synth/TrackingVideo.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/videoio.hpp>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/dataset/Dataset.h"
#include "harness/dataset/FrameLoader.h"

namespace rgbdbench::synth {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

harness::Sequence Square(const fs::path& folder) {
    testing::SyntheticSequenceSpec spec;
    spec.width = 320;
    spec.height = 240;
    spec.square_px = 60;
    harness::DatasetOptions options;
    options.path = testing::WritePtbSequence(folder, spec);
    return harness::LoadDataset(options).front();
}

std::vector<TrackerBoxes> Trackers(const harness::Sequence& sequence, int count) {
    std::vector<TrackerBoxes> trackers;
    for (int t = 0; t < count; ++t) {
        TrackerBoxes boxes{"tracker_number_" + std::to_string(t), sequence.ground_truth};
        for (auto& box : boxes.boxes) {  // beside the ground truth, not over it
            box->x += 8.0 * (t + 1);
            box->y += 8.0 * (t + 1);
        }
        boxes.boxes[3] = std::nullopt;  // reports the target absent in frame 4
        trackers.push_back(boxes);
    }
    return trackers;
}

TEST(TrackingVideo, FrameShowsRgbBesideDepthUnderALegendThatWraps) {
    testing::TemporaryFolder dir("video");
    const harness::Sequence sequence = Square(dir.Path());
    harness::FrameLoader loader(sequence);
    const harness::Frame frame = loader.Load(0);
    TrackingVideoParams params;
    const cv::Mat one = MakeTrackingVideoFrame(sequence, frame, Trackers(sequence, 1), params);
    EXPECT_EQ(one.cols, 640);  // two 320-px images side by side
    EXPECT_GT(one.rows, 240);  // and the legend above
    EXPECT_EQ(one.rows % 2, 0);
    // Six long names do not fit one row of 640 px: the legend takes more rows.
    const cv::Mat six = MakeTrackingVideoFrame(sequence, frame, Trackers(sequence, 6), params);
    EXPECT_GT(six.rows, one.rows);
    EXPECT_EQ(six.cols, 640);
    // The tile sits under the legend: its bottom row is the image's, not the legend's grey.
    const cv::Vec3b legend_grey = one.at<cv::Vec3b>(2, one.cols - 3);
    EXPECT_EQ(legend_grey, cv::Vec3b(32, 32, 32));
}

TEST(TrackingVideo, WritesEveryFrameAndReadsBack) {
    testing::TemporaryFolder dir("video");
    const harness::Sequence sequence = Square(dir.Path());
    const fs::path out = dir.Path() / "out" / "square.mp4";
    TrackingVideoParams params;
    WriteTrackingVideo(sequence, Trackers(sequence, 2), params, out);
    ASSERT_TRUE(fs::is_regular_file(out));
    for (const auto& entry : fs::directory_iterator(out.parent_path()))
        EXPECT_EQ(entry.path(), out) << "a temporary file was left behind";
    cv::VideoCapture capture(out.string(), cv::CAP_FFMPEG);
    ASSERT_TRUE(capture.isOpened());
    int frames = 0;
    cv::Mat image, first;
    while (capture.read(image)) {
        if (frames == 0) first = image.clone();
        ++frames;
    }
    EXPECT_EQ(frames, sequence.FrameCount());
    EXPECT_EQ(first.cols, 640);
    // The ground-truth box's top edge (green, 2 px) survives the compression: on the RGB half,
    // halfway along the edge, green dominates.
    harness::FrameLoader loader(sequence);
    const cv::Mat expected =
        MakeTrackingVideoFrame(sequence, loader.Load(0), Trackers(sequence, 2), params);
    const int legend = expected.rows - 240;
    const metrics::Box& box = *sequence.ground_truth[0];
    const cv::Vec3b edge =
        first.at<cv::Vec3b>(legend + static_cast<int>(box.y), static_cast<int>(box.x + box.w / 2));
    EXPECT_GT(edge[1], edge[0] + 40) << edge;
    EXPECT_GT(edge[1], edge[2] + 40) << edge;
}

TEST(TrackingVideo, RefusesOtherFormats) {
    testing::TemporaryFolder dir("video");
    const harness::Sequence sequence = Square(dir.Path());
    EXPECT_THAT([&] { WriteTrackingVideo(sequence, {}, {}, dir.Path() / "x.gif"); },
                ThrowsMessage<harness::Error>(HasSubstr("x.gif: the video must be .mp4")));
}

}  // namespace
}  // namespace rgbdbench::synth
