// The reader of recordings without labels (datasets/depth_sequence.h): both layouts, the
// depth-only read, and its errors.
#include "datasets/depth_sequence.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "datasets/camera_file.h"
#include "datasets/depth_png.h"
#include "datasets/hand_mask_rule.h"
#include "datasets/png_io.h"
#include "test_files.h"

namespace handtrack::datasets {
namespace {

namespace fs = std::filesystem;
using testing::AllOf;
using testing::ElementsAre;
using testing::HasSubstr;
using testing_files::DataErrorOf;
using testing_files::TinyCamera;

class DepthSequenceTest : public testing::Test {
 protected:
  // Frames of constant raw depth 100 + i into dir, named depth_<first + i>.png.
  void WriteFrames(const fs::path& dir, int frames, int first = 0) {
    fs::create_directories(dir);
    const CameraIntrinsics cam = TinyCamera();
    for (int i = 0; i < frames; ++i) {
      WriteDepthPng(dir / ("depth_" + std::to_string(first + i) + ".png"), cam.width, cam.height,
                    std::vector<uint16_t>(cam.width * cam.height, static_cast<uint16_t>(100 + i)));
    }
  }

  const testing_files::TempFolder folder_{"depth_sequence_test"};
  const fs::path root_ = folder_.path();
};

// Masks named after the depth frames (<kind>_<first + i>.png), of width x height, 1 = the
// left half.
void WriteMasks(const fs::path& dir, int frames, int first, int width, int height,
                const std::string& kind = "mask") {
  fs::create_directories(dir);
  std::vector<uint16_t> mask(width * height, 0);
  for (int i = 0; i < width * height; ++i) mask[i] = (i % width < width / 2) ? 255 : 0;
  for (int i = 0; i < frames; ++i)
    WritePng(dir / (kind + "_" + std::to_string(first + i) + ".png"), width, height, 1, 8, mask);
}

// A mask WriteMasks wrote at 32x24, read back: 1 on the left half.
void ExpectLeftHalfMask(const std::vector<uint8_t>& mask) {
  ASSERT_EQ(mask.size(), 32u * 24u);
  EXPECT_EQ(mask[0], 1);
  EXPECT_EQ(mask[31], 0);
}

TEST_F(DepthSequenceTest, ReadsHandMasks) {
  WriteCameraJson(root_ / "camera.json", TinyCamera());
  WriteFrames(root_ / "s" / "tof" / "depth", 3, 27);
  WriteMasks(root_ / "s" / "tof" / "mask", 3, 27, 32, 24);
  const Sequence seq = ReadDepthSequence(FindRecording(root_), "s");
  ASSERT_EQ(seq.mask_files.size(), 3u);
  EXPECT_EQ(seq.mask_files[2], root_ / "s" / "tof" / "mask" / "mask_29.png");
  ExpectLeftHalfMask(ReadSequenceMask(seq, 2));
}

TEST_F(DepthSequenceTest, ReadsObjectMasksBesideTheHandMasks) {
  WriteCameraJson(root_ / "camera.json", TinyCamera());
  WriteFrames(root_ / "s" / "tof" / "depth", 3, 27);
  WriteMasks(root_ / "s" / "tof" / "object", 3, 27, 32, 24, "object");
  const Recording recording = FindRecording(root_);
  // Object masks say where the hand may be hidden: without hand masks they mean nothing.
  EXPECT_THAT(DataErrorOf([&] { ReadDepthSequence(recording, "s"); }),
              AllOf(HasSubstr("object masks but no hand masks")));
  WriteMasks(root_ / "s" / "tof" / "mask", 3, 27, 32, 24);
  const Sequence seq = ReadDepthSequence(recording, "s");
  ASSERT_EQ(seq.object_mask_files.size(), 3u);
  EXPECT_EQ(seq.object_mask_files[1], root_ / "s" / "tof" / "object" / "object_28.png");
  ExpectLeftHalfMask(ReadSequenceObjectMask(seq, 1));
  fs::remove(root_ / "s" / "tof" / "object" / "object_29.png");
  EXPECT_THAT(
      DataErrorOf([&] { ReadDepthSequence(recording, "s"); }),
      AllOf(HasSubstr("object_29.png"), HasSubstr("no object mask"), HasSubstr("does not exist")));
}

TEST_F(DepthSequenceTest, NoMaskFolderNoMasks) {
  WriteCameraJson(root_ / "camera.json", TinyCamera());
  WriteFrames(root_ / "s" / "tof" / "depth", 2);
  EXPECT_TRUE(ReadDepthSequence(FindRecording(root_), "s").mask_files.empty());
}

TEST_F(DepthSequenceTest, RejectsAMissingOrWrongSizeMaskNamingTheFile) {
  WriteCameraJson(root_ / "camera.json", TinyCamera());
  WriteFrames(root_ / "s" / "tof" / "depth", 3);
  WriteMasks(root_ / "s" / "tof" / "mask", 2, 0, 32, 24);
  const Recording recording = FindRecording(root_);
  EXPECT_THAT(DataErrorOf([&] { ReadDepthSequence(recording, "s"); }),
              AllOf(HasSubstr("mask_2.png"), HasSubstr("does not exist")));
  WriteMasks(root_ / "s" / "tof" / "mask", 1, 2, 32, 24);
  WriteMasks(root_ / "s" / "tof" / "mask", 1, 1, 16, 24);  // frame 1: the wrong size
  const Sequence seq = ReadDepthSequence(recording, "s");
  EXPECT_THAT(DataErrorOf([&] { ReadSequenceMask(seq, 1); }),
              AllOf(HasSubstr("mask_1.png"), HasSubstr("16x24"), HasSubstr("32x24")));
  WriteMasks(root_ / "s" / "tof" / "mask", 1, 0, 32, 20);  // the first: stops the read
  EXPECT_THAT(DataErrorOf([&] { ReadDepthSequence(recording, "s"); }),
              AllOf(HasSubstr("mask_0.png"), HasSubstr("32x20")));
}

// The colour rule on typical pixels of the vendored sequences (their colour images).
TEST(HandColourRuleTest, SkinAgainstTheObjectsAndTheWristband) {
  EXPECT_TRUE(IsHandColour(200, 150, 130));   // skin
  EXPECT_TRUE(IsHandColour(140, 100, 95));    // skin in shade
  EXPECT_TRUE(IsHandColour(200, 160, 170));   // pinkish skin
  EXPECT_FALSE(IsHandColour(210, 30, 50));    // the red bar
  EXPECT_FALSE(IsHandColour(120, 20, 30));    // the red bar in shade
  EXPECT_FALSE(IsHandColour(235, 235, 230));  // the white foam
  EXPECT_FALSE(IsHandColour(40, 90, 170));    // the blue wristband
  EXPECT_FALSE(IsHandColour(0, 0, 0));        // no colour (outside the colour image)
  DepthImage depth;
  depth.width = 2, depth.height = 1;
  depth.depth_mm = {300, 0};
  const std::vector<uint16_t> rgb = {200, 150, 130, 200, 150, 130};
  EXPECT_THAT(HandMaskFromColour(rgb, depth), ElementsAre(1, 0));  // no depth: not hand
}

// The object rule on the same pixels: the bar and the foam, also in shade, are object;
// skin, the wristband and the black outside the colour image are not.
TEST(HandColourRuleTest, ObjectIsTheBarAndTheFoamWhereNotHand) {
  EXPECT_TRUE(IsObjectColour(210, 30, 50));     // the red bar
  EXPECT_TRUE(IsObjectColour(120, 20, 30));     // the red bar in shade
  EXPECT_TRUE(IsObjectColour(235, 235, 230));   // the white foam
  EXPECT_TRUE(IsObjectColour(110, 110, 105));   // the white foam in shade
  EXPECT_FALSE(IsObjectColour(200, 150, 130));  // skin
  EXPECT_FALSE(IsObjectColour(200, 160, 170));  // pinkish skin
  EXPECT_FALSE(IsObjectColour(40, 90, 170));    // the blue wristband
  EXPECT_FALSE(IsObjectColour(0, 0, 0));        // no colour
  DepthImage depth;
  depth.width = 3, depth.height = 1;
  depth.depth_mm = {300, 300, 0};
  const std::vector<uint16_t> rgb = {235, 235, 230, 235, 235, 230, 235, 235, 230};
  // The second pixel is hand by the hand mask given: never both; the third has no depth.
  EXPECT_THAT(ObjectMaskFromColour(rgb, depth, {0, 1, 0}), ElementsAre(1, 0, 0));
  EXPECT_THROW(ObjectMaskFromColour(rgb, depth, {0, 1}), std::invalid_argument);
}

TEST_F(DepthSequenceTest, DexterLayoutWithoutLabels) {
  WriteCameraJson(root_ / "camera.json", TinyCamera());
  WriteFrames(root_ / "b" / "tof" / "depth", 3, 27);
  WriteFrames(root_ / "a" / "tof" / "depth", 2);
  const Recording recording = FindRecording(root_);
  EXPECT_EQ(recording.layout, RecordingLayout::kDexter);
  EXPECT_THAT(recording.sequences, ElementsAre("a", "b"));
  const Sequence seq = ReadDepthSequence(recording, "b");
  EXPECT_EQ(seq.name, "b");
  ASSERT_EQ(seq.depth_files.size(), 3u);
  EXPECT_EQ(seq.depth_files[0].filename(), "depth_27.png");
  EXPECT_TRUE(seq.labels.empty());
  EXPECT_EQ(seq.camera.width, TinyCamera().width);
  EXPECT_FLOAT_EQ(ReadSequenceFrame(seq, 2).at(0, 0), 102);
  SequenceOptions first_two;
  first_two.max_frames = 2;
  EXPECT_EQ(ReadDepthSequence(recording, "b", first_two).depth_files.size(), 2u);
  // A label file, when there is one, is not read (here, not even valid).
  folder_.Write("b/annotations/Pos3D.txt", "not labels");
  EXPECT_EQ(ReadDepthSequence(recording, "b").depth_files.size(), 3u);
}

TEST_F(DepthSequenceTest, PlainFolderIsOneSequence) {
  const fs::path dir = root_ / "recording";
  WriteFrames(dir, 4);
  WriteCameraJson(dir / "camera.json", TinyCamera());
  const Recording recording = FindRecording(dir.string() + "/");  // a trailing slash too
  EXPECT_EQ(recording.layout, RecordingLayout::kPlainFolder);
  EXPECT_THAT(recording.sequences, ElementsAre("recording"));
  const Sequence seq = ReadDepthSequence(recording, "recording");
  EXPECT_EQ(seq.depth_files.size(), 4u);
  EXPECT_FLOAT_EQ(ReadSequenceFrame(seq, 3).at(5, 5), 103);
  EXPECT_THAT(DataErrorOf([&] { ReadDepthSequence(recording, "other"); }),
              HasSubstr("sequence other: " + dir.string() +
                        "/ is a plain folder of depth frames, its one sequence is recording"));
}

TEST_F(DepthSequenceTest, Errors) {
  EXPECT_THAT(DataErrorOf([&] { FindRecording(root_ / "missing"); }), HasSubstr("does not exist"));
  fs::create_directories(root_ / "empty");
  EXPECT_THAT(
      DataErrorOf([&] { FindRecording(root_ / "empty"); }),
      HasSubstr((root_ / "empty").string() + ": no depth frames: neither sequence folders"));
  WriteFrames(root_ / "nocamera", 2);
  EXPECT_THAT(DataErrorOf([&] { FindRecording(root_ / "nocamera"); }),
              HasSubstr("a plain folder of depth PNGs needs a camera.json"));
  WriteFrames(root_ / "rec" / "s" / "tof" / "depth", 1);
  WriteCameraJson(root_ / "rec" / "camera.json", TinyCamera());
  const Recording recording = FindRecording(root_ / "rec");
  EXPECT_THAT(
      DataErrorOf([&] { ReadDepthSequence(recording, "nope"); }),
      HasSubstr("sequence nope: folder " + (root_ / "rec" / "nope").string() + " does not exist"));
  // The depth files' errors are the Dexter reader's.
  folder_.Write("rec/s/tof/depth/depth_1.png", "not a png");
  const Sequence seq = ReadDepthSequence(recording, "s");
  EXPECT_THAT(DataErrorOf([&] { ReadSequenceFrame(seq, 1); }), HasSubstr("sequence s frame 1: "));
  fs::create_directories(root_ / "rec" / "t" / "tof" / "depth");
  EXPECT_THAT(DataErrorOf([&] { ReadDepthSequence(FindRecording(root_ / "rec"), "t"); }),
              HasSubstr("sequence t: no depth PNGs in"));
}

}  // namespace
}  // namespace handtrack::datasets
