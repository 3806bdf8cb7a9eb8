// The reader of recordings without labels (datasets/depth_sequence.h): both layouts, the
// depth-only read, and its errors.
#include "datasets/depth_sequence.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "datasets/camera_file.h"
#include "datasets/depth_png.h"
#include "test_files.h"

namespace handtrack::datasets {
namespace {

namespace fs = std::filesystem;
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
