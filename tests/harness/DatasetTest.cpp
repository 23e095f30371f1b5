#include <gtest/gtest.h>

#include <fstream>

#include "TestData.h"
#include "harness/common/Error.h"
#include "harness/dataset/Dataset.h"
#include "harness/dataset/PtbDataset.h"
#include "harness/dataset/StcDataset.h"

namespace rgbdbench::harness {
namespace {

namespace fs = std::filesystem;
using testing::SyntheticSequenceSpec;
using testing::TemporaryFolder;
using testing::WriteText;

std::string LoadError(const fs::path& path) {
    try {
        DatasetOptions options;
        options.path = path;
        LoadDataset(options);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(PtbDataset, PairsFramesThroughFramesJsonWithRepeats) {
    TemporaryFolder dir("ptb");
    SyntheticSequenceSpec spec;
    const fs::path folder = testing::WritePtbSequence(dir.Path(), spec);
    const Sequence s = LoadPtbSequence(folder, {});
    ASSERT_EQ(s.FrameCount(), spec.frames);
    EXPECT_EQ(s.dataset, "ptb");
    // Colour ids repeat 1,2,2,4,4,... (files c = 0,1,1,3,3,...): frames 1 and 2 share a file.
    EXPECT_EQ(s.frames[1].rgb, s.frames[2].rgb);
    EXPECT_NE(s.frames[1].depth, s.frames[2].depth);
    EXPECT_EQ(s.frames[0].rgb.filename(), "r-0-1.png");
    EXPECT_EQ(s.frames[3].rgb.filename(), "r-3000-4.png");
    EXPECT_EQ(s.depth_encoding, DepthEncoding::kMillimetres);
    EXPECT_DOUBLE_EQ(s.intrinsics.fx, 575.8);
    EXPECT_DOUBLE_EQ(s.intrinsics.cx, 80);
    EXPECT_DOUBLE_EQ(s.init_box.x, spec.start_x);
    ASSERT_TRUE(s.HasGroundTruth());
    EXPECT_DOUBLE_EQ(s.ground_truth[3]->x, spec.start_x + 3 * spec.shift_x_px);
}

TEST(PtbDataset, RawDepthFolderMeansBitRotatedEncoding) {
    TemporaryFolder dir("ptb");
    SyntheticSequenceSpec spec;
    spec.raw_ptb_depth = true;
    const Sequence s = LoadPtbSequence(testing::WritePtbSequence(dir.Path(), spec), {});
    EXPECT_EQ(s.depth_encoding, DepthEncoding::kPtbBitRotated);
    DatasetOptions corrected;
    corrected.depth = DepthSource::kCorrected;
    EXPECT_THROW(LoadPtbSequence(dir.Path() / spec.name, corrected), Error);
}

TEST(PtbDataset, MissingFrameFileNamesIt) {
    TemporaryFolder dir("ptb");
    const fs::path folder = testing::WritePtbSequence(dir.Path(), {});
    fs::remove(folder / "corrected_depth" / "d-5007-6.png");
    EXPECT_NE(LoadError(folder).find("d-5007-6.png: missing (frame 6 of frames.json)"),
              std::string::npos);
}

TEST(PtbDataset, FramesJsonShorterThanGroundTruth) {
    TemporaryFolder dir("ptb");
    SyntheticSequenceSpec spec;
    const fs::path folder = testing::WritePtbSequence(dir.Path(), spec);
    std::ofstream(folder / (spec.name + ".txt"), std::ios::app) << "1,2,3,4\n";
    const std::string error = LoadError(folder);
    EXPECT_NE(error.find("square.txt: ground truth has 13 lines but the sequence has 12 frames"),
              std::string::npos)
        << error;
}

TEST(PtbDataset, FramesJsonProblemsAreNamed) {
    TemporaryFolder dir("ptb");
    const fs::path folder = testing::WritePtbSequence(dir.Path(), {});
    WriteText(folder / "frames.json", "{\"length\": 12, \"K\": [[1,0,0],[0,1,0],[0,0,1]]}");
    EXPECT_NE(LoadError(folder).find("frames.json: missing key 'imageTimestamp'"),
              std::string::npos);
    WriteText(folder / "frames.json", "{\"length\": 12, ");
    EXPECT_NE(LoadError(folder).find("frames.json: not valid JSON"), std::string::npos);
    // Found by FuzzFramesJson: a number too large for a double is an out_of_range, not a
    // parse_error, inside the JSON library.
    WriteText(folder / "frames.json", "{\"K\": 1E100082111111111111111111111111]");
    EXPECT_NE(LoadError(folder).find("frames.json: not valid JSON"), std::string::npos);
    WriteText(folder / "frames.json",
              "{\"length\": 3, \"K\": [[1,0,0],[0,1,0],[0,0,1]], \"imageTimestamp\": [0,1], "
              "\"imageFrameID\": [1,2,3], \"depthTimestamp\": [0,1,2], \"depthFrameID\": [1,2,3]}");
    EXPECT_NE(LoadError(folder).find("'imageTimestamp' has 2 entries but length is 3"),
              std::string::npos);
}

TEST(PtbDataset, EmptySequenceIsRefused) {
    TemporaryFolder dir("ptb");
    const fs::path folder = testing::WritePtbSequence(dir.Path(), {});
    WriteText(folder / "frames.json",
              "{\"length\": 0, \"K\": [[1,0,0],[0,1,0],[0,0,1]], \"imageTimestamp\": [], "
              "\"imageFrameID\": [], \"depthTimestamp\": [], \"depthFrameID\": []}");
    EXPECT_NE(LoadError(folder).find("frames.json: 'length' must be a positive integer"),
              std::string::npos);
}

TEST(StcDataset, EmptySequenceIsRefused) {
    TemporaryFolder dir("stc");
    fs::create_directories(dir.Path() / "empty" / "RGB");
    fs::create_directories(dir.Path() / "empty" / "Depth");
    EXPECT_NE(LoadError(dir.Path() / "empty").find("RGB: no %08d.png frames"), std::string::npos);
}

TEST(StcDataset, ReadsNumberedFramesAndGroundTruth) {
    TemporaryFolder dir("stc");
    SyntheticSequenceSpec spec;
    spec.name = "cup_move";
    const fs::path folder = testing::WriteStcSequence(dir.Path(), spec);
    const Sequence s = LoadStcSequence(folder, {});
    EXPECT_EQ(s.FrameCount(), spec.frames);
    EXPECT_EQ(s.frames[0].rgb.filename(), "00000001.png");
    EXPECT_DOUBLE_EQ(s.init_box.x, spec.start_x);
    EXPECT_DOUBLE_EQ(s.intrinsics.fx, kDefaultIntrinsics.fx);
}

TEST(StcDataset, GapInNumberingIsAMissingFrame) {
    TemporaryFolder dir("stc");
    const fs::path folder = testing::WriteStcSequence(dir.Path(), {});
    fs::remove(folder / "RGB" / "00000004.png");
    EXPECT_NE(LoadError(folder).find("RGB/00000004.png: missing"), std::string::npos);
}

TEST(Dataset, FolderOfSequencesWithCategoriesAndSelection) {
    TemporaryFolder dir("ds");
    SyntheticSequenceSpec a, b;
    a.name = "alpha";
    b.name = "beta";
    testing::WritePtbSequence(dir.Path(), a);
    testing::WritePtbSequence(dir.Path(), b);
    WriteText(dir.Path() / "categories.json",
              "{\"alpha\": [\"rigid\", \"small\"], \"beta\": [\"human\"]}");
    DatasetOptions options;
    options.path = dir.Path();
    auto sequences = LoadDataset(options);
    ASSERT_EQ(sequences.size(), 2u);
    EXPECT_EQ(sequences[0].name, "alpha");
    EXPECT_EQ(sequences[0].categories, (std::vector<std::string>{"rigid", "small"}));
    options.sequences = {"beta"};
    options.max_frames = 5;
    sequences = LoadDataset(options);
    ASSERT_EQ(sequences.size(), 1u);
    EXPECT_EQ(sequences[0].FrameCount(), 5);
    EXPECT_EQ(sequences[0].ground_truth.size(), 5u);
    options.sequences = {"gamma"};
    EXPECT_THROW(LoadDataset(options), Error);
    WriteText(dir.Path() / "categories.json", "{\"alpha\": \"rigid\"}");
    EXPECT_NE(LoadError(dir.Path()).find("categories.json: /alpha must be an array"),
              std::string::npos);
}

TEST(Dataset, EmptyOrUnknownFolder) {
    TemporaryFolder dir("ds");
    EXPECT_NE(LoadError(dir.Path()).find("no sequences found"), std::string::npos);
    EXPECT_NE(LoadError(dir.Path() / "nope").find("does not exist"), std::string::npos);
}

TEST(Dataset, ReferenceGroundTruthFromAnotherFolder) {
    TemporaryFolder dir("ds");
    SyntheticSequenceSpec spec;
    spec.write_ground_truth = false;
    const fs::path folder = testing::WritePtbSequence(dir.Path(), spec);
    std::string corners;
    for (int i = 0; i < spec.frames; ++i) corners += "10,20,40,60\n";
    WriteText(dir.Path() / "ref" / (spec.name + ".txt"), corners);
    DatasetOptions options;
    options.path = folder;
    options.ground_truth_dir = dir.Path() / "ref";
    options.ground_truth_format = BoxFormat::kX1Y1X2Y2;
    options.ground_truth_note = "reference";
    const auto sequences = LoadDataset(options);
    ASSERT_TRUE(sequences[0].HasGroundTruth());
    EXPECT_DOUBLE_EQ(sequences[0].ground_truth[0]->w, 30);
    EXPECT_EQ(sequences[0].ground_truth_note, "reference");
}

TEST(PtbDataset, RealBag1) {
    const fs::path data = testing::SharedDataDir();
    if (data.empty() || !fs::is_directory(data / "ptb" / "bag1"))
        GTEST_SKIP()
            << "../shared/data/ptb/bag1 not present; this test reads the real PTB sequence";
    const Sequence s = LoadPtbSequence(data / "ptb" / "bag1", {});
    EXPECT_EQ(s.FrameCount(), 273);
    EXPECT_EQ(s.depth_encoding, DepthEncoding::kMillimetres);  // corrected_depth/
    EXPECT_EQ(s.frames[0].rgb.filename(), "r-0-1.png");
    EXPECT_EQ(s.frames[1].rgb, s.frames[2].rgb);  // image ids 1,3,3,5,5,...
    EXPECT_EQ(s.frames[1].rgb.filename(), "r-100014-3.png");
    EXPECT_DOUBLE_EQ(s.init_box.x, 167);
    EXPECT_DOUBLE_EQ(s.init_box.h, 192);
    EXPECT_NEAR(s.intrinsics.fx, 575.8157496, 1e-9);
    EXPECT_FALSE(s.HasGroundTruth());
}

}  // namespace
}  // namespace rgbdbench::harness
