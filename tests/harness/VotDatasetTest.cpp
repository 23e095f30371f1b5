// VOT-layout datasets (CDTB / VOT-RGBD, DepthTrack): fixtures written in both shapes, read
// through LoadDataset's layout detection, and every malformed input named by file and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/dataset/Dataset.h"
#include "harness/dataset/FrameLoader.h"
#include "harness/dataset/VotDataset.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing::SyntheticSequenceSpec;
using testing::TemporaryFolder;
using testing::VotShape;
using testing::WriteText;

std::vector<Sequence> Load(const fs::path& path) {
    DatasetOptions options;
    options.path = path;
    return LoadDataset(options);
}

std::string LoadError(const fs::path& path) {
    try {
        Load(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

SyntheticSequenceSpec Spec(const std::string& name) {
    SyntheticSequenceSpec spec;
    spec.name = name;
    spec.frames = 8;
    return spec;
}

TEST(VotDataset, ReadsTheCdtbShapeThroughListTxt) {
    TemporaryFolder dir("vot");
    testing::WriteVotSequence(dir.Path(), Spec("box_room"), VotShape::kCdtb);
    testing::WriteVotSequence(dir.Path(), Spec("apple"), VotShape::kCdtb);
    testing::WriteVotSequence(dir.Path(), Spec("not_listed"), VotShape::kCdtb);
    WriteText(dir.Path() / "list.txt", "box_room\napple\n\n");
    const std::vector<Sequence> sequences = Load(dir.Path());
    ASSERT_EQ(sequences.size(), 2u);  // only what list.txt names, sorted
    const Sequence& s = sequences[1];
    EXPECT_EQ(s.name, "box_room");
    EXPECT_EQ(s.dataset, "vot");
    ASSERT_EQ(s.FrameCount(), 8);
    EXPECT_EQ(s.frames[0].rgb, dir.Path() / "box_room" / "color" / "00000001.jpg");
    EXPECT_EQ(s.frames[7].depth, dir.Path() / "box_room" / "depth" / "00000008.png");
    EXPECT_EQ(s.depth_encoding, DepthEncoding::kMillimetres);
    EXPECT_DOUBLE_EQ(s.intrinsics.fx, kDefaultIntrinsics.fx);
    EXPECT_EQ(s.image_size.width, 160);
    EXPECT_EQ(s.image_size.height, 120);

    const SyntheticSequenceSpec spec = Spec("box_room");
    double box[4];
    testing::SquareBox(spec, 0, box);
    EXPECT_DOUBLE_EQ(s.init_box.x, box[0]);
    ASSERT_EQ(s.ground_truth.size(), 8u);
    testing::SquareBox(spec, 2, box);  // the polygon row: its bounds are the square
    ASSERT_TRUE(s.ground_truth[2]);
    EXPECT_DOUBLE_EQ(s.ground_truth[2]->x, box[0]);
    EXPECT_DOUBLE_EQ(s.ground_truth[2]->w, box[2]);
    EXPECT_FALSE(s.ground_truth[6]);  // nan row
    EXPECT_TRUE(s.ground_truth_note.empty());

    EXPECT_THAT(s.frame_tags.at("full-occlusion"),
                ElementsAre(false, false, false, false, false, false, true, false));
    EXPECT_THAT(s.categories, ElementsAre("full-occlusion"));  // camera-motion is never set
    DatasetOptions first_five;
    first_five.path = dir.Path() / "box_room";
    first_five.max_frames = 5;
    EXPECT_EQ(LoadDataset(first_five).front().frame_tags.at("full-occlusion").size(), 5u);

    // Depth is plain millimetres: the target square at 1200 mm, the background at 3000 mm.
    FrameLoader loader(s);
    const Frame frame = loader.Load(0);
    EXPECT_EQ(frame.depth.at<uint16_t>(static_cast<int>(s.init_box.y) + 5,
                                       static_cast<int>(s.init_box.x) + 5),
              1200);
    EXPECT_EQ(frame.depth.at<uint16_t>(2, 2), 3000);
    EXPECT_EQ(frame.rgb.type(), CV_8UC3);
}

TEST(VotDataset, ReadsTheDepthTrackShapeWithoutSequenceFiles) {
    TemporaryFolder dir("vot");
    testing::WriteVotSequence(dir.Path(), Spec("cup01_indoor"), VotShape::kDepthTrack);
    const std::vector<Sequence> sequences = Load(dir.Path());
    ASSERT_EQ(sequences.size(), 1u);
    const Sequence& s = sequences[0];
    EXPECT_EQ(s.dataset, "vot");
    ASSERT_EQ(s.FrameCount(), 8);
    EXPECT_EQ(s.frames[3].depth.filename(), "00000004.png");
    double box[4];
    testing::SquareBox(Spec("cup01_indoor"), 3, box);  // the mask row: bounds of its pixels
    ASSERT_TRUE(s.ground_truth[3]);
    EXPECT_DOUBLE_EQ(s.ground_truth[3]->x, box[0]);
    EXPECT_DOUBLE_EQ(s.ground_truth[3]->y, box[1]);
    EXPECT_DOUBLE_EQ(s.ground_truth[3]->w, box[2]);
    EXPECT_DOUBLE_EQ(s.ground_truth[3]->h, box[3]);
    EXPECT_FALSE(s.ground_truth[6]);
    EXPECT_THAT(s.categories, ElementsAre("occlusion"));  // from occlusion.label
    // One sequence folder given directly reads the same.
    EXPECT_EQ(Load(dir.Path() / "cup01_indoor").front().FrameCount(), 8);
}

TEST(VotDataset, HonoursTheSequenceFileAsWritten) {
    TemporaryFolder dir("vot");
    const fs::path root = testing::WriteVotSequence(dir.Path(), Spec("s"), VotShape::kCdtb);
    // Move the frames to other names and point the sequence file at them.
    fs::create_directories(root / "images");
    for (int i = 1; i <= 8; ++i) {
        char from[32], to[32];
        std::snprintf(from, sizeof from, "%08d.jpg", i);
        std::snprintf(to, sizeof to, "rgb_%05d.jpg", i);
        fs::rename(root / "color" / from, root / "images" / to);
    }
    fs::rename(root / "groundtruth.txt", root / "gt.txt");
    WriteText(
        root / "sequence",
        "# a comment\nchannels.color = images\\rgb_%05d.jpg\nchannels.depth=depth\n"
        "length=6\nwidth=320\nheight=240\ngroundtruth=gt.txt\nintrinsics=500,501,159.5,119.5\n"
        "uid=abc\n");
    // A depth channel without an extension is a folder of %08d.jpg files, as in the toolkit:
    // those do not exist here.
    EXPECT_THAT(LoadError(root), HasSubstr("depth/00000001.jpg: missing (depth frame 1 of 6)"));
    WriteText(
        root / "sequence",
        "channels.color=images/rgb_%05d.jpg\nchannels.depth=depth/%08d.png\n"
        "length=6\nwidth=320\nheight=240\ngroundtruth=gt.txt\nintrinsics=500,501,159.5,119.5\n");
    EXPECT_THAT(LoadError(root), HasSubstr("gt.txt: 8 regions but the sequence has 6 frames"));
    std::string gt;
    for (int i = 0; i < 4; ++i) gt += "40,40,30,30\n";
    WriteText(root / "gt.txt", gt);
    const Sequence s = Load(root).front();
    EXPECT_EQ(s.FrameCount(), 6);
    EXPECT_EQ(s.frames[5].rgb.filename(), "rgb_00006.jpg");
    EXPECT_EQ(s.image_size.width, 320);  // as the file says, not as the images are
    EXPECT_DOUBLE_EQ(s.intrinsics.fy, 501);
    EXPECT_DOUBLE_EQ(s.intrinsics.cx, 159.5);
    // Fewer regions than frames: padded as absent, as the toolkit does, and said.
    ASSERT_EQ(s.ground_truth.size(), 6u);
    EXPECT_FALSE(s.ground_truth[4]);
    EXPECT_THAT(s.ground_truth_note, HasSubstr("4 regions for 6 frames"));
    // The dataset entry's intrinsics win over the file's.
    DatasetOptions options;
    options.path = root;
    options.intrinsics = Intrinsics{600, 600, 80, 60};
    EXPECT_DOUBLE_EQ(LoadDataset(options).front().intrinsics.fx, 600);
}

TEST(VotDataset, ErrorsNameTheFileAndLine) {
    TemporaryFolder dir("vot");
    const fs::path root = testing::WriteVotSequence(dir.Path(), Spec("s"), VotShape::kCdtb);
    const fs::path sequence_file = root / "sequence";
    WriteText(sequence_file, "channels.color=color/%08d_%d.jpg\n");
    EXPECT_THAT(LoadError(root), HasSubstr(sequence_file.string() + ":1: frame pattern"));
    WriteText(sequence_file, "channels.color=color/%08d.bmp\n");
    EXPECT_THAT(LoadError(root), HasSubstr(":1: channels.color = 'color/%08d.bmp'"));
    WriteText(sequence_file, "channels.color=color/%08d.jpg\nthis is not a property\n");
    EXPECT_THAT(LoadError(root), HasSubstr(sequence_file.string() + ":2: expected key=value"));
    WriteText(sequence_file, "channels.color=color/%08d.jpg\nlength=many\n");
    EXPECT_THAT(LoadError(root), HasSubstr(":2: length must be a positive integer"));
    WriteText(sequence_file, "channels.color=color/%08d.jpg\nlength=9\n");
    EXPECT_THAT(LoadError(root), HasSubstr("00000009.jpg: missing (colour frame 9 of 9)"));
    WriteText(sequence_file, "channels.color=color/%08d.jpg\nchannels.depth=depth/%08d.png\n");
    fs::remove(root / "depth" / "00000005.png");
    EXPECT_THAT(LoadError(root), HasSubstr("00000005.png: missing (depth frame 5 of 8)"));
    WriteText(sequence_file, "channels.color=color/%08d.jpg\n");

    WriteText(root / "groundtruth.txt", "nan,nan,nan,nan\n1,2,3,4\n");
    EXPECT_THAT(LoadError(root), HasSubstr("groundtruth.txt:1: the first region"));
    WriteText(root / "groundtruth.txt", "1,2,3,4\n1,2,3\n");
    EXPECT_THAT(LoadError(root), HasSubstr("groundtruth.txt:2: 3 values"));
    WriteText(root / "groundtruth.txt", "1,2,3,4\n");
    WriteText(root / "full-occlusion.tag", "0\nyes\n");
    EXPECT_THAT(LoadError(root), HasSubstr("full-occlusion.tag:2: a tag line must be 0 or 1"));
    fs::remove(root / "full-occlusion.tag");

    WriteText(root / "groundtruth_2.txt", "1,2,3,4\n");
    EXPECT_THAT(LoadError(root), HasSubstr("multi-object sequences"));
    fs::remove(root / "groundtruth_2.txt");

    WriteText(dir.Path() / "list.txt", "s\n\nmissing\n");
    EXPECT_THAT(LoadError(dir.Path()),
                HasSubstr("list.txt:3: sequence folder 'missing' does not exist"));
    WriteText(dir.Path() / "list.txt", "s\ns\n");
    EXPECT_THAT(LoadError(dir.Path()), HasSubstr("list.txt:2: sequence 's' is listed twice"));
}

TEST(VotDataset, FramePatterns) {
    EXPECT_EQ(ExpandFramePattern("%08d.jpg", 12, "w"), "00000012.jpg");
    EXPECT_EQ(ExpandFramePattern("f%d.png", 12, "w"), "f12.png");
    EXPECT_EQ(ExpandFramePattern("100%%_%4d.png", 7, "w"), "100%_   7.png");
    EXPECT_THROW(ExpandFramePattern("%s.png", 1, "w"), Error);
    EXPECT_THROW(ExpandFramePattern("frame.png", 1, "w"), Error);
}

TEST(VotDataset, OtherLayoutsRecordTheirImageSize) {
    TemporaryFolder dir("vot");
    testing::WriteStcSequence(dir.Path(), Spec("stc_seq"));
    const Sequence s = Load(dir.Path()).front();
    EXPECT_EQ(s.dataset, "stc");
    EXPECT_EQ(s.image_size.width, 160);
    EXPECT_EQ(s.image_size.height, 120);
}

}  // namespace
}  // namespace rgbdbench::harness
