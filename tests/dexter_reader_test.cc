// Dexter 1 reader tests on tiny hand-made fixtures, each in its own temporary folder.
#include "datasets/dexter_reader.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>

#include "datasets/camera_file.h"
#include "datasets/depth_format.h"
#include "datasets/depth_png.h"
#include "datasets/label_axes.h"
#include "datasets/label_text.h"
#include "datasets/png_io.h"
#include "datasets/sequence_labels.h"
#include "test_files.h"

namespace handtrack::datasets {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

using testing_files::DataErrorOf;
using testing_files::TinyCamera;

LabelFrame FrameAt(double z, double x0 = 0, double y0 = 0) {
  LabelFrame frame;
  for (int i = 0; i < kNumLabelPoints; ++i) {
    frame.point_mm[i] = {x0 + i, y0 - i, z + 0.5 * i};
    frame.valid[i] = true;
  }
  return frame;
}

class DexterReaderTest : public testing::Test {
 protected:
  void SetUp() override { WriteCameraJson(root_ / "camera.json", TinyCamera()); }

  fs::path WriteText(const fs::path& relative, const std::string& text) {
    return folder_.Write(relative, text);
  }

  fs::path DepthDir(const std::string& seq) {
    const fs::path dir = root_ / seq / "tof" / "depth";
    fs::create_directories(dir);
    return dir;
  }

  fs::path LabelFile(const std::string& seq) {
    fs::create_directories(root_ / seq / "annotations");
    return root_ / seq / "annotations" / "Pos3D.txt";
  }

  // A sequence of constant-depth frames (raw value 100 + frame number) and labels.
  void MakeSequence(const std::string& seq, int depth_frames, int label_frames) {
    const fs::path dir = DepthDir(seq);
    const CameraIntrinsics cam = TinyCamera();
    for (int i = 0; i < depth_frames; ++i) {
      WriteDepthPng(dir / ("depth_" + std::to_string(i) + ".png"), cam.width, cam.height,
                    std::vector<uint16_t>(cam.width * cam.height, static_cast<uint16_t>(100 + i)));
    }
    WritePos3D(LabelFile(seq), std::vector<LabelFrame>(label_frames, FrameAt(300)));
  }

  const testing_files::TempFolder folder_{"dexter_reader_test"};
  const fs::path root_ = folder_.path();
};

// ---------------------------------------------------------------- labels

TEST_F(DexterReaderTest, Pos3DRoundTrip) {
  std::vector<LabelFrame> frames = {FrameAt(300, 12.3456, -7.25), FrameAt(412.5, -40.0001, 3)};
  frames[1].valid[2] = false;
  frames[1].point_mm[2].setZero();
  const fs::path file = root_ / "Pos3D.txt";
  WritePos3D(file, frames);

  const std::vector<LabelFrame> read = ReadPos3D(file);
  ASSERT_EQ(read.size(), frames.size());
  for (size_t f = 0; f < frames.size(); ++f) {
    for (int i = 0; i < kNumLabelPoints; ++i) {
      EXPECT_EQ(read[f].valid[i], frames[f].valid[i]) << "frame " << f << " point " << i;
      EXPECT_TRUE(read[f].point_mm[i].isApprox(frames[f].point_mm[i], 1e-9) ||
                  (read[f].point_mm[i] - frames[f].point_mm[i]).norm() < 1e-4)
          << "frame " << f << " point " << i;
    }
  }
}

TEST_F(DexterReaderTest, InvalidPointsAreWrittenAsTheRealMarker) {
  LabelFrame frame = FrameAt(300);
  frame.valid[0] = false;
  const fs::path file = root_ / "Pos3D.txt";
  WritePos3D(file, {frame});
  std::ifstream in(file);
  std::string first_line;
  std::getline(in, first_line);
  EXPECT_EQ(first_line, "3.2001e+007, 3.2001e+007, 3.2001e+007");
}

TEST_F(DexterReaderTest, Pos2DRoundTrip) {
  std::vector<Label2dFrame> frames(2);
  for (int f = 0; f < 2; ++f) {
    for (int i = 0; i < kNumLabelPoints; ++i) {
      frames[f].uv[i] = {10.25 * i + f, 3.5 + i};
      frames[f].valid[i] = true;
    }
  }
  frames[0].valid[5] = false;
  frames[0].uv[5].setZero();
  const fs::path file = root_ / "Pos2D.txt";
  WritePos2D(file, frames);
  const std::vector<Label2dFrame> read = ReadPos2D(file);
  ASSERT_EQ(read.size(), 2u);
  for (int f = 0; f < 2; ++f) {
    for (int i = 0; i < kNumLabelPoints; ++i) {
      EXPECT_EQ(read[f].valid[i], frames[f].valid[i]);
      EXPECT_NEAR((read[f].uv[i] - frames[f].uv[i]).norm(), 0.0, 1e-9);
    }
  }
}

TEST_F(DexterReaderTest, RealMissingMarkerIsInvalid) {
  const fs::path file = WriteText("Pos3D.txt",
                                  "3.2001e+007, 3.2001e+007, 3.2001e+007\n"
                                  "1, 2, 3\n"
                                  "-3.2001e+007, 5, 6\n"
                                  "1, 2, 3\n1, 2, 3\n1, 2, 3\n\n");
  const std::vector<LabelFrame> frames = ReadPos3D(file);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_FALSE(frames[0].valid[0]);
  EXPECT_EQ(frames[0].point_mm[0], Eigen::Vector3d::Zero());
  EXPECT_TRUE(frames[0].valid[1]);
  EXPECT_EQ(frames[0].point_mm[1], Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(frames[0].valid[2]);  // one marker coordinate is enough
  EXPECT_EQ(frames[0].point_mm[2], Eigen::Vector3d::Zero());
}

TEST_F(DexterReaderTest, ToleratesCrlfSpacesExtraBlankLinesAndNoFinalBlankLine) {
  const fs::path file = WriteText("Pos3D.txt",
                                  "1,2,3\r\n 4 , 5 , 6 \r\n7, 8, 9\t\r\n1, 1, 1\r\n2, 2, 2\r\n"
                                  "3, 3, 3\r\n\r\n\r\n   \r\n"
                                  "-1.5e2, +2, 3\n1, 1, 1\n1, 1, 1\n1, 1, 1\n1, 1, 1\n1, 1, 1");
  const std::vector<LabelFrame> frames = ReadPos3D(file);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].point_mm[1], Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(frames[0].point_mm[2], Eigen::Vector3d(7, 8, 9));
  EXPECT_EQ(frames[1].point_mm[0], Eigen::Vector3d(-150, 2, 3));
}

TEST_F(DexterReaderTest, PartialLastFrameThrowsNamingTheFile) {
  const fs::path file = WriteText("Pos3D.txt",
                                  "1, 2, 3\n1, 2, 3\n1, 2, 3\n1, 2, 3\n1, 2, 3\n1, 2, 3\n\n"
                                  "1, 2, 3\n1, 2, 3\n");
  const std::string message = DataErrorOf([&] { ReadPos3D(file); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("partial"));
  EXPECT_THAT(message, HasSubstr("frame 1"));
}

TEST_F(DexterReaderTest, BlankLineInsideAFrameThrows) {
  const fs::path file = WriteText("Pos3D.txt", "1, 2, 3\n1, 2, 3\n\n1, 2, 3\n");
  const std::string message = DataErrorOf([&] { ReadPos3D(file); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("line 3"));
}

TEST_F(DexterReaderTest, GarbageLineThrowsWithLineNumberAndText) {
  const fs::path file = WriteText("Pos3D.txt",
                                  "1, 2, 3\n1, 2, 3\n1, 2, 3\n1, 2, 3\n1, 2, 3\n1, 2, 3\n\n"
                                  "1, 2, 3\nhello, 2, 3\n");
  const std::string message = DataErrorOf([&] { ReadPos3D(file); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("line 9"));
  EXPECT_THAT(message, HasSubstr("hello, 2, 3"));
}

TEST_F(DexterReaderTest, WrongNumberOfValuesThrows) {
  const fs::path file = WriteText("Pos3D.txt", "1, 2\n");
  EXPECT_THAT(DataErrorOf([&] { ReadPos3D(file); }), HasSubstr("line 1"));
  const fs::path file2 = WriteText("Pos2D.txt", "1, 2, 3\n");
  EXPECT_THAT(DataErrorOf([&] { ReadPos2D(file2); }), HasSubstr("line 1"));
}

TEST_F(DexterReaderTest, NanOrInfInLabelsThrows) {
  for (const char* bad : {"nan", "inf", "-inf", "NaN"}) {
    SCOPED_TRACE(bad);
    const fs::path file = WriteText("Pos3D.txt", std::string("1, 2, 3\n1, ") + bad + ", 3\n");
    const std::string message = DataErrorOf([&] { ReadPos3D(file); });
    EXPECT_THAT(message, HasSubstr(file.string()));
    EXPECT_THAT(message, HasSubstr("line 2"));
  }
}

TEST_F(DexterReaderTest, NanOrInfInPos2DThrows) {
  for (const char* bad : {"nan", "inf", "-inf", "infinity"}) {
    SCOPED_TRACE(bad);
    const fs::path file = WriteText("Pos2D.txt", std::string("1, 2\n") + bad + ", 3\n");
    const std::string message = DataErrorOf([&] { ReadPos2D(file); });
    EXPECT_THAT(message, HasSubstr(file.string()));
    EXPECT_THAT(message, HasSubstr("line 2 (frame 0)"));
    EXPECT_THAT(message, HasSubstr("not finite"));
  }
}

TEST_F(DexterReaderTest, MalformedNumbersThrowNamingTheField) {
  // Each as the second field of the first line.
  for (const char* bad : {"1e999", "+-5", "--5", "0x10", "1.2.3", "5mm", "", "1 2"}) {
    SCOPED_TRACE(bad);
    const std::string text = std::string("1, ") + bad + ", 3\n";
    const std::string message = DataErrorOf([&] { ParsePos3D(text, "labels.txt"); });
    EXPECT_THAT(message, HasSubstr("labels.txt: line 1 (frame 0): cannot parse \"" +
                                   std::string(bad) + "\""));
  }
}

TEST_F(DexterReaderTest, PartialLastFrameOfPos2DThrows) {
  const fs::path file = WriteText("Pos2D.txt", "1, 2\n1, 2\n1, 2\n");
  const std::string message = DataErrorOf([&] { ReadPos2D(file); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("last frame 0 is partial: 3 of 6 points"));
}

TEST_F(DexterReaderTest, LongGarbageLineIsCutInTheMessage) {
  const std::string garbage(100000, 'x');
  const std::string message = DataErrorOf([&] { ParsePos3D(garbage, "binary.txt"); });
  EXPECT_THAT(message, HasSubstr("binary.txt: line 1"));
  EXPECT_THAT(message, HasSubstr("(100000 characters)"));
  EXPECT_LT(message.size(), 400u);
}

TEST_F(DexterReaderTest, InMemoryParsersMatchTheFileReadersAndNameTheSource) {
  std::vector<LabelFrame> frames = {FrameAt(300), FrameAt(310, 5, 6)};
  frames[1].valid[4] = false;
  frames[1].point_mm[4].setZero();
  const fs::path file = root_ / "Pos3D.txt";
  WritePos3D(file, frames);
  std::stringstream text;
  text << std::ifstream(file, std::ios::binary).rdbuf();
  const std::vector<LabelFrame> parsed = ParsePos3D(text.str(), "memory");
  const std::vector<LabelFrame> read = ReadPos3D(file);
  ASSERT_EQ(parsed.size(), read.size());
  for (size_t f = 0; f < read.size(); ++f) {
    EXPECT_EQ(parsed[f].valid, read[f].valid);
    for (int i = 0; i < kNumLabelPoints; ++i) EXPECT_EQ(parsed[f].point_mm[i], read[f].point_mm[i]);
  }
  EXPECT_EQ(ParsePos2D("", "empty").size(), 0u);
  EXPECT_THAT(DataErrorOf([&] { ParsePos2D("1, 2\nx, 2\n", "in-memory 2D"); }),
              HasSubstr("in-memory 2D: line 2 (frame 0)"));
}

TEST_F(DexterReaderTest, MissingLabelFileThrows) {
  const fs::path file = root_ / "nope" / "Pos3D.txt";
  EXPECT_THAT(DataErrorOf([&] { ReadPos3D(file); }), HasSubstr(file.string()));
  EXPECT_THAT(DataErrorOf([&] { ReadPos2D(file); }), HasSubstr(file.string()));
}

TEST_F(DexterReaderTest, WritingANonFiniteValidPointThrows) {
  LabelFrame frame = FrameAt(300);
  frame.point_mm[3].x() = std::numeric_limits<double>::quiet_NaN();
  const fs::path file = root_ / "Pos3D.txt";
  const std::string message = DataErrorOf([&] { WritePos3D(file, {frame}); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("point 3"));
}

// ---------------------------------------------------------------- camera

TEST_F(DexterReaderTest, CameraJsonRoundTrip) {
  const CameraIntrinsics camera = ReadDatasetCamera(root_);
  const CameraIntrinsics expected = TinyCamera();
  EXPECT_EQ(camera.width, expected.width);
  EXPECT_EQ(camera.height, expected.height);
  EXPECT_DOUBLE_EQ(camera.fx, expected.fx);
  EXPECT_DOUBLE_EQ(camera.fy, expected.fy);
  EXPECT_DOUBLE_EQ(camera.cx, expected.cx);
  EXPECT_DOUBLE_EQ(camera.cy, expected.cy);
}

TEST_F(DexterReaderTest, NoCameraJsonMeansSenz3d) {
  fs::remove(root_ / "camera.json");
  const CameraIntrinsics camera = ReadDatasetCamera(root_);
  EXPECT_EQ(camera.width, Senz3dIntrinsics().width);
  EXPECT_DOUBLE_EQ(camera.fx, Senz3dIntrinsics().fx);
}

TEST_F(DexterReaderTest, CameraJsonMissingKeyThrowsNamingFileAndKey) {
  const fs::path file =
      WriteText("camera.json", R"({"fx": 30, "cx": 16, "cy": 12, "width": 32, "height": 24})");
  const std::string message = DataErrorOf([&] { ReadDatasetCamera(root_); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("\"fy\""));
}

TEST_F(DexterReaderTest, CameraJsonWrongTypeThrowsNamingTheKey) {
  const fs::path file = WriteText(
      "camera.json", R"({"fx": 30, "fy": 30, "cx": 16, "cy": 12, "width": "32", "height": 24})");
  const std::string message = DataErrorOf([&] { ReadCameraJson(file); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("\"width\""));
}

TEST_F(DexterReaderTest, CameraJsonInvalidValuesOrSyntaxThrow) {
  const fs::path file = WriteText(
      "camera.json", R"({"fx": -1, "fy": 30, "cx": 16, "cy": 12, "width": 32, "height": 24})");
  EXPECT_THAT(DataErrorOf([&] { ReadCameraJson(file); }), HasSubstr(file.string()));
  WriteText("camera.json", R"({"fx": 30, )");
  EXPECT_THAT(DataErrorOf([&] { ReadCameraJson(file); }), HasSubstr(file.string()));
  WriteText("camera.json", "[1, 2]");
  EXPECT_THAT(DataErrorOf([&] { ReadCameraJson(file); }), HasSubstr(file.string()));
}

constexpr const char* kTinyIntrinsics =
    R"("fx": 30, "fy": 30, "cx": 16, "cy": 12, "width": 32, "height": 24)";

TEST_F(DexterReaderTest, CameraJsonDepthKeysDefaultToSixteenBitMillimetres) {
  const CameraFile file = ReadCameraFile(root_ / "camera.json");  // written without them
  EXPECT_EQ(file.depth.encoding, DepthEncoding::kU16);
  EXPECT_EQ(file.depth.unit_mm, 1.0);
  WriteText("camera.json", fmt::format(R"({{{}, "depth_unit_mm": 0.125, "depth_encoding":
      "nyu_rgb", "note": "where the numbers come from"}})",
                                       kTinyIntrinsics));
  const CameraFile read = ReadDatasetCameraFile(root_);
  EXPECT_EQ(read.depth.encoding, DepthEncoding::kNyuRgb);
  EXPECT_EQ(read.depth.unit_mm, 0.125);
  EXPECT_EQ(read.camera.width, 32);
}

TEST_F(DexterReaderTest, CameraJsonBadDepthKeysThrowNamingFileKeyAndValue) {
  struct Case {
    std::string extra, expected;
  };
  for (const Case& c : std::vector<Case>{
           {R"("depth_encoding": "u32")", "\"depth_encoding\" must be one of u16, nyu_rgb"},
           {R"("depth_encoding": 16)", "\"depth_encoding\""},
           {R"("depth_unit_mm": 0)", "\"depth_unit_mm\" must be a positive"},
           {R"("depth_unit_mm": -0.125)", "-0.125"},
           {R"("depth_unit_mm": "0.125")", "\"depth_unit_mm\" must be a number"},
           {R"("depth_units": 0.125)", "unknown key \"depth_units\""},
           {R"("note": 3)", "\"note\" must be a string"}}) {
    const fs::path file =
        WriteText("camera.json", fmt::format("{{{}, {}}}", kTinyIntrinsics, c.extra));
    const std::string message = DataErrorOf([&] { ReadCameraFile(file); });
    EXPECT_THAT(message, HasSubstr(file.string())) << c.extra;
    EXPECT_THAT(message, HasSubstr(c.expected)) << c.extra;
  }
}

TEST_F(DexterReaderTest, DepthUnitScalesAndDexterCodesStayInMillimetres) {
  const CameraIntrinsics cam = TinyCamera();
  std::vector<uint16_t> raw(cam.width * cam.height, 4000);
  raw[1] = 32001;  // Dexter's "no measurement" at 1 mm; 4000.125 mm at 0.125 mm
  raw[2] = 65535;
  const fs::path file = root_ / "d.png";
  WriteDepthPng(file, cam.width, cam.height, raw);
  const DepthImage mm = ReadDepthPng(file, cam);
  EXPECT_EQ(mm.at(0, 0), 4000.f);
  EXPECT_EQ(mm.at(1, 0), 0.f);
  EXPECT_EQ(mm.at(2, 0), 0.f);
  const DepthImage fine = ReadDepthPng(file, cam, {DepthEncoding::kU16, 0.125});
  EXPECT_EQ(fine.at(0, 0), 500.f);
  EXPECT_EQ(fine.at(1, 0), 4000.125f);
  EXPECT_FLOAT_EQ(fine.at(2, 0), 8191.875f);
}

TEST_F(DexterReaderTest, NyuRgbDepthIsGreenHighByteBlueLowByte) {
  const CameraIntrinsics cam = TinyCamera();
  std::vector<uint16_t> rgb(cam.width * cam.height * 3, 0);
  auto set = [&](int u, int v, std::array<uint16_t, 3> r_g_b) {
    std::copy(r_g_b.begin(), r_g_b.end(), rgb.begin() + 3 * (v * cam.width + u));
  };
  set(1, 0, {0x77, 0x02, 0xDF});  // R, G, B: (2 << 8) | 223 = 735; R unused
  set(3, 2, {0x00, 0x07, 0xD1});  // 2001, the NYU background
  set(5, 4, {0x00, 0x7D, 0x01});  // 32001: no measurement
  const fs::path file = root_ / "nyu.png";
  WritePng(file, cam.width, cam.height, 3, 8, rgb);
  const DepthFormat nyu{DepthEncoding::kNyuRgb, 1.0};
  const DepthImage depth = ReadDepthPng(file, cam, nyu);
  EXPECT_EQ(depth.at(1, 0), 735.f);
  EXPECT_EQ(depth.at(3, 2), 2001.f);
  EXPECT_EQ(depth.at(5, 4), 0.f);
  EXPECT_EQ(depth.at(0, 0), 0.f);

  // Each encoding refuses the other's images, naming the file and the encoding.
  std::string message = DataErrorOf([&] { ReadDepthPng(file, cam); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("16-bit single-channel"));
  const fs::path u16 = root_ / "u16.png";
  WriteDepthPng(u16, cam.width, cam.height, std::vector<uint16_t>(cam.width * cam.height, 500));
  message = DataErrorOf([&] { ReadDepthPng(u16, cam, nyu); });
  EXPECT_THAT(message, HasSubstr(u16.string()));
  EXPECT_THAT(message, HasSubstr("nyu_rgb expects an 8-bit 3-channel image"));
}

TEST_F(DexterReaderTest, SequenceUsesTheCameraJsonDepthFormat) {
  WriteText("camera.json", fmt::format(R"({{{}, "depth_unit_mm": 0.5}})", kTinyIntrinsics));
  const CameraIntrinsics cam = TinyCamera();
  WriteDepthPng(DepthDir("seq") / "0.png", cam.width, cam.height,
                std::vector<uint16_t>(cam.width * cam.height, 800));
  WritePos3D(LabelFile("seq"), {FrameAt(400)});
  const Sequence seq = ReadSequence(root_, "seq");
  EXPECT_EQ(seq.depth_format.unit_mm, 0.5);
  EXPECT_EQ(ReadSequenceFrame(seq, 0).at(7, 7), 400.f);
}

// ---------------------------------------------------------------- depth PNGs

TEST_F(DexterReaderTest, DepthCodesMapToZeroAndOtherValuesAreExact) {
  const CameraIntrinsics cam = TinyCamera();
  std::vector<uint16_t> raw(cam.width * cam.height, 700);
  raw[0] = 0;
  raw[1] = kNoDepth;
  raw[2] = 65535;
  raw[3] = 1;
  raw[4] = 32000;
  raw[cam.width + 5] = 12345;  // row 1, column 5
  const fs::path file = root_ / "d.png";
  WriteDepthPng(file, cam.width, cam.height, raw);

  const DepthImage depth = ReadDepthPng(file, cam);
  ASSERT_EQ(depth.width, cam.width);
  ASSERT_EQ(depth.height, cam.height);
  EXPECT_EQ(depth.at(0, 0), 0.f);
  EXPECT_EQ(depth.at(1, 0), 0.f);
  EXPECT_EQ(depth.at(2, 0), 0.f);
  EXPECT_EQ(depth.at(3, 0), 1.f);
  EXPECT_EQ(depth.at(4, 0), 32000.f);
  EXPECT_EQ(depth.at(5, 1), 12345.f);
  EXPECT_EQ(depth.at(31, 23), 700.f);
}

TEST_F(DexterReaderTest, CorruptPngThrowsNamingTheFile) {
  std::mt19937 rng(7);
  std::string bytes(500, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
  const fs::path random_file = WriteText("random.png", bytes);
  std::string message = DataErrorOf([&] { ReadDepthPng(random_file, TinyCamera()); });
  EXPECT_THAT(message, HasSubstr(random_file.string()));
  EXPECT_THAT(message, HasSubstr("cannot decode"));

  // A real PNG cut in half.
  const CameraIntrinsics cam = TinyCamera();
  std::vector<uint16_t> raw(cam.width * cam.height);
  for (size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<uint16_t>(i * 37 % 5000);
  const fs::path good = root_ / "good.png";
  WriteDepthPng(good, cam.width, cam.height, raw);
  std::stringstream content;
  content << std::ifstream(good, std::ios::binary).rdbuf();
  const std::string png = content.str();
  const fs::path truncated = WriteText("truncated.png", png.substr(0, png.size() / 2));
  message = DataErrorOf([&] { ReadDepthPng(truncated, cam); });
  EXPECT_THAT(message, HasSubstr(truncated.string()));

  const fs::path empty = WriteText("empty.png", "");
  EXPECT_THAT(DataErrorOf([&] { ReadDepthPng(empty, cam); }), HasSubstr(empty.string()));
}

TEST_F(DexterReaderTest, MissingPngThrowsNamingTheFile) {
  const fs::path file = root_ / "missing.png";
  EXPECT_THAT(DataErrorOf([&] { ReadDepthPng(file, TinyCamera()); }), HasSubstr(file.string()));
}

TEST_F(DexterReaderTest, EightBitPngThrows) {
  const fs::path file = root_ / "gray8.png";
  WritePng(file, 32, 24, 1, 8, std::vector<uint16_t>(32 * 24, 100));
  const std::string message = DataErrorOf([&] { ReadDepthPng(file, TinyCamera()); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("8-bit"));
}

TEST_F(DexterReaderTest, ColourPngThrows) {
  const fs::path file = root_ / "colour.png";
  WritePng(file, 32, 24, 3, 8, std::vector<uint16_t>(32 * 24 * 3, 2));
  std::string message = DataErrorOf([&] { ReadDepthPng(file, TinyCamera()); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("3 channels"));

  const fs::path file16 = root_ / "colour16.png";
  WritePng(file16, 32, 24, 3, 16, std::vector<uint16_t>(32 * 24 * 3, 2));
  message = DataErrorOf([&] { ReadDepthPng(file16, TinyCamera()); });
  EXPECT_THAT(message, HasSubstr("16-bit"));
  EXPECT_THAT(message, HasSubstr("3 channels"));
}

TEST_F(DexterReaderTest, WrongSizeThrowsWithBothSizes) {
  const fs::path file = root_ / "small.png";
  WriteDepthPng(file, 16, 12, std::vector<uint16_t>(16 * 12, 300));
  const std::string message = DataErrorOf([&] { ReadDepthPng(file, TinyCamera()); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("16x12"));
  EXPECT_THAT(message, HasSubstr("32x24"));
}

// The bytes of a 16-bit depth PNG of the tiny camera, as written by WriteDepthPng.
std::string TinyPngBytes(const fs::path& dir) {
  const CameraIntrinsics cam = TinyCamera();
  std::vector<uint16_t> raw(cam.width * cam.height);
  for (size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<uint16_t>(200 + i);
  const fs::path file = dir / "tiny_bytes.png";
  WriteDepthPng(file, cam.width, cam.height, raw);
  std::stringstream content;
  content << std::ifstream(file, std::ios::binary).rdbuf();
  return content.str();
}

std::span<const uint8_t> AsBytes(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

TEST_F(DexterReaderTest, DecodeDepthPngMatchesReadDepthPng) {
  const std::string png = TinyPngBytes(root_);
  const DepthImage decoded = DecodeDepthPng(AsBytes(png), TinyCamera(), "memory");
  const DepthImage read = ReadDepthPng(root_ / "tiny_bytes.png", TinyCamera());
  EXPECT_EQ(decoded.depth_mm, read.depth_mm);
  EXPECT_EQ(decoded.at(3, 0), 203.f);
  EXPECT_THAT(DataErrorOf([&] { DecodeDepthPng(AsBytes(png.substr(0, 40)), TinyCamera(), "cut"); }),
              HasSubstr("cut: cannot decode"));
}

TEST_F(DexterReaderTest, HugeSizeInPngHeaderIsRejectedBeforeDecoding) {
  std::string png = TinyPngBytes(root_);
  // IHDR width at bytes 16..19 (big-endian): 100000 x 24 (the CRC is now wrong, too).
  png[16] = 0, png[17] = 0x01, png[18] = static_cast<char>(0x86), png[19] = static_cast<char>(0xa0);
  const std::string message =
      DataErrorOf([&] { DecodeDepthPng(AsBytes(png), TinyCamera(), "big"); });
  EXPECT_THAT(message, HasSubstr("big: image is 100000x24 but the camera is 32x24"));
}

TEST_F(DexterReaderTest, OtherImageFormatsNamedPngAreRejected) {
  // A TIFF (its header, then zeros) named .png: only PNGs are decoded.
  const fs::path file =
      WriteText("depth_0.png", std::string("II*\0\x08\0\0\0", 8) + std::string(64, '\0'));
  const std::string message = DataErrorOf([&] { ReadDepthPng(file, TinyCamera()); });
  EXPECT_THAT(message, HasSubstr(file.string()));
  EXPECT_THAT(message, HasSubstr("not a PNG"));
}

TEST_F(DexterReaderTest, PngWithoutIhdrFirstIsRejected) {
  std::string png = TinyPngBytes(root_);
  png[12] = 'X';  // chunk type IHDR -> XHDR
  EXPECT_THAT(DataErrorOf([&] { DecodeDepthPng(AsBytes(png), TinyCamera(), "m"); }),
              HasSubstr("m: cannot decode image: corrupt PNG header"));
  EXPECT_THAT(DataErrorOf([&] { DecodeDepthPng(AsBytes(png.substr(0, 20)), TinyCamera(), "m"); }),
              HasSubstr("m: cannot decode image: truncated PNG header"));
  EXPECT_THAT(DataErrorOf([&] { DecodeDepthPng({}, TinyCamera(), "m"); }),
              HasSubstr("m: cannot decode image: the file is empty"));
}

TEST_F(DexterReaderTest, WriteDepthPngChecksSizeAndFolder) {
  const fs::path file = root_ / "x.png";
  EXPECT_THAT(DataErrorOf([&] { WriteDepthPng(file, 4, 4, std::vector<uint16_t>(15)); }),
              HasSubstr(file.string()));
  const fs::path unwritable = root_ / "no_such_folder" / "x.png";
  EXPECT_THAT(DataErrorOf([&] { WriteDepthPng(unwritable, 4, 4, std::vector<uint16_t>(16)); }),
              HasSubstr(unwritable.string()));
}

// ---------------------------------------------------------------- sequences

TEST_F(DexterReaderTest, FramesAreSortedByNumber) {
  const fs::path dir = DepthDir("seq");
  const CameraIntrinsics cam = TinyCamera();
  for (int number : {10, 2, 1, 3, 4, 5, 6, 7, 8, 9}) {
    WriteDepthPng(dir / ("depth_" + std::to_string(number) + ".png"), cam.width, cam.height,
                  std::vector<uint16_t>(cam.width * cam.height, static_cast<uint16_t>(number)));
  }
  WritePos3D(LabelFile("seq"), std::vector<LabelFrame>(10, FrameAt(300)));

  const Sequence seq = ReadSequence(root_, "seq");
  ASSERT_EQ(seq.depth_files.size(), 10u);
  ASSERT_EQ(seq.labels.size(), 10u);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(ReadSequenceFrame(seq, i).at(0, 0), static_cast<float>(i + 1)) << "frame " << i;
  }
  EXPECT_EQ(seq.depth_files[1].filename(), "depth_2.png");
  EXPECT_EQ(seq.depth_files[9].filename(), "depth_10.png");
}

TEST_F(DexterReaderTest, CountMismatchKeepsCommonPrefixAndWarns) {
  MakeSequence("seq", 5, 3);
  const Sequence seq = ReadSequence(root_, "seq");
  EXPECT_EQ(seq.depth_files.size(), 3u);
  EXPECT_EQ(seq.labels.size(), 3u);
  ASSERT_FALSE(seq.warnings.empty());
  EXPECT_THAT(seq.warnings[0], HasSubstr("5 depth frames"));
  EXPECT_THAT(seq.warnings[0], HasSubstr("3 label frames"));

  MakeSequence("seq2", 2, 4);
  const Sequence seq2 = ReadSequence(root_, "seq2");
  EXPECT_EQ(seq2.depth_files.size(), 2u);
  EXPECT_EQ(seq2.labels.size(), 2u);
}

TEST_F(DexterReaderTest, MaxFramesTruncates) {
  MakeSequence("seq", 5, 4);
  SequenceOptions options;
  options.max_frames = 2;
  const Sequence seq = ReadSequence(root_, "seq", options);
  EXPECT_EQ(seq.depth_files.size(), 2u);
  EXPECT_EQ(seq.labels.size(), 2u);
  for (const std::string& warning : seq.warnings) {
    EXPECT_THAT(warning, testing::Not(HasSubstr("label frames")));
  }
}

TEST_F(DexterReaderTest, GapInNumberingWarns) {
  const fs::path dir = DepthDir("seq");
  const CameraIntrinsics cam = TinyCamera();
  for (int number : {1, 2, 4}) {
    WriteDepthPng(dir / ("depth_" + std::to_string(number) + ".png"), cam.width, cam.height,
                  std::vector<uint16_t>(cam.width * cam.height, static_cast<uint16_t>(number)));
  }
  WritePos3D(LabelFile("seq"), std::vector<LabelFrame>(3, FrameAt(300)));
  const Sequence seq = ReadSequence(root_, "seq");
  ASSERT_EQ(seq.depth_files.size(), 3u);
  EXPECT_EQ(ReadSequenceFrame(seq, 2).at(0, 0), 4.f);
  ASSERT_FALSE(seq.warnings.empty());
  EXPECT_THAT(seq.warnings[0], HasSubstr("missing"));
  EXPECT_THAT(seq.warnings[0], HasSubstr(": 3;"));
}

TEST_F(DexterReaderTest, HugeGapInNumberingIsCountedNotEnumerated) {
  const fs::path dir = DepthDir("seq");
  const CameraIntrinsics cam = TinyCamera();
  for (const char* name : {"depth_0.png", "depth_999999999999999.png"}) {
    WriteDepthPng(dir / name, cam.width, cam.height,
                  std::vector<uint16_t>(cam.width * cam.height, 300));
  }
  WritePos3D(LabelFile("seq"), std::vector<LabelFrame>(2, FrameAt(300)));
  const Sequence seq = ReadSequence(root_, "seq");
  ASSERT_EQ(seq.depth_files.size(), 2u);
  ASSERT_FALSE(seq.warnings.empty());
  EXPECT_THAT(seq.warnings[0], HasSubstr("999999999999998 frame number(s) missing"));
  EXPECT_THAT(seq.warnings[0], HasSubstr(": 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, ...;"));
}

TEST_F(DexterReaderTest, DepthFileWithoutNumberOrDuplicateNumberThrows) {
  MakeSequence("seq", 2, 2);
  const CameraIntrinsics cam = TinyCamera();
  const fs::path unnumbered = DepthDir("seq") / "depth.png";
  WriteDepthPng(unnumbered, cam.width, cam.height, std::vector<uint16_t>(cam.width * cam.height));
  EXPECT_THAT(DataErrorOf([&] { ReadSequence(root_, "seq"); }), HasSubstr(unnumbered.string()));

  fs::remove(unnumbered);
  const fs::path duplicate = DepthDir("seq") / "depth_01.png";
  WriteDepthPng(duplicate, cam.width, cam.height, std::vector<uint16_t>(cam.width * cam.height));
  EXPECT_THAT(DataErrorOf([&] { ReadSequence(root_, "seq"); }), HasSubstr(duplicate.string()));
}

TEST_F(DexterReaderTest, BadDepthFrameInSequenceNamesFrameAndFile) {
  MakeSequence("seq", 3, 3);
  const fs::path bad = WriteText(fs::path("seq") / "tof" / "depth" / "depth_1.png", "not a png");
  const std::string message = DataErrorOf([&] { ReadSequence(root_, "seq"); });
  EXPECT_THAT(message, HasSubstr(bad.string()));
  EXPECT_THAT(message, HasSubstr("frame 1"));
}

// Frames after the first kAxisCheckFrames are decoded only when asked for, with the same
// message.
TEST_F(DexterReaderTest, BadDepthFrameLateInSequenceNamesFrameAndFileWhenRead) {
  const int n = kAxisCheckFrames + 3;
  MakeSequence("seq", n, n);
  const fs::path bad = WriteText(
      fs::path("seq") / "tof" / "depth" / fmt::format("depth_{}.png", n - 1), "not a png");
  const Sequence seq = ReadSequence(root_, "seq");
  EXPECT_EQ(seq.first_depth.size(), static_cast<size_t>(kAxisCheckFrames));
  EXPECT_EQ(ReadSequenceFrame(seq, n - 2).at(0, 0), static_cast<float>(100 + n - 2));
  const std::string message = DataErrorOf([&] { ReadSequenceFrame(seq, n - 1); });
  EXPECT_THAT(message, HasSubstr(bad.string()));
  EXPECT_THAT(message, HasSubstr(fmt::format("sequence seq frame {}", n - 1)));
  EXPECT_THROW(ReadSequenceFrame(seq, n), std::out_of_range);
}

TEST_F(DexterReaderTest, EmptySequenceFolderThrows) {
  DepthDir("seq");
  WritePos3D(LabelFile("seq"), {FrameAt(300)});
  WriteText(fs::path("seq") / "tof" / "depth" / "notes.txt", "not a depth image");
  const std::string message = DataErrorOf([&] { ReadSequence(root_, "seq"); });
  EXPECT_THAT(message, HasSubstr("no depth PNGs"));
  EXPECT_THAT(message, HasSubstr((root_ / "seq").string()));
}

TEST_F(DexterReaderTest, EmptySequenceFolderWithoutLabelsReportsTheMissingDepth) {
  DepthDir("seq");
  std::string message = DataErrorOf([&] { ReadSequence(root_, "seq"); });
  EXPECT_THAT(message, HasSubstr("sequence seq: no depth PNGs in"));
  fs::remove_all(root_ / "seq" / "tof");
  message = DataErrorOf([&] { ReadSequence(root_, "seq"); });
  EXPECT_THAT(message, HasSubstr("depth folder " + (root_ / "seq" / "tof" / "depth").string() +
                                 " does not exist"));
}

TEST_F(DexterReaderTest, EmptyLabelFileThrows) {
  MakeSequence("seq", 2, 2);
  WriteText(fs::path("seq") / "annotations" / "Pos3D.txt", "\n\n");
  EXPECT_THAT(DataErrorOf([&] { ReadSequence(root_, "seq"); }), HasSubstr("contains no frames"));
}

TEST_F(DexterReaderTest, MissingLabelsOrSequenceThrows) {
  MakeSequence("seq", 2, 2);
  fs::remove(LabelFile("seq"));
  EXPECT_THAT(DataErrorOf([&] { ReadSequence(root_, "seq"); }), HasSubstr("Pos3D.txt"));
  EXPECT_THAT(DataErrorOf([&] { ReadSequence(root_, "other"); }), HasSubstr("other"));
}

TEST_F(DexterReaderTest, NonExistentRootThrows) {
  const fs::path missing = root_ / "does_not_exist";
  EXPECT_THAT(DataErrorOf([&] { ReadSequence(missing, "seq"); }), HasSubstr(missing.string()));
  EXPECT_THAT(DataErrorOf([&] { ListSequences(missing); }), HasSubstr(missing.string()));
  EXPECT_THAT(DataErrorOf([&] { ListSequences(root_ / "camera.json"); }), HasSubstr("camera.json"));
}

TEST_F(DexterReaderTest, ListSequencesFindsFoldersWithDepth) {
  MakeSequence("b_seq", 1, 1);
  MakeSequence("a_seq", 1, 1);
  fs::create_directories(root_ / "no_depth" / "tof");
  EXPECT_EQ(ListSequences(root_), (std::vector<std::string>{"a_seq", "b_seq"}));
}

// ---------------------------------------------------------------- label axes

TEST(DexterLabelAxesTest, NamesRoundTripAndApplyNegatesValidPointsOnly) {
  for (LabelAxes axes :
       {LabelAxes::kAsIs, LabelAxes::kNegateX, LabelAxes::kNegateY, LabelAxes::kNegateXY}) {
    EXPECT_EQ(ParseLabelAxes(LabelAxesName(axes)), axes);
  }
  EXPECT_STREQ(LabelAxesName(LabelAxes::kNegateXY), "neg-xy");
  EXPECT_EQ(ParseLabelAxes("negx"), std::nullopt);
  EXPECT_EQ(ParseLabelAxes(""), std::nullopt);

  LabelFrame frame = FrameAt(300, 5, 7);
  frame.valid[1] = false;
  frame.point_mm[1] = {1, 2, 3};  // not zero, to see that it is left alone
  const LabelFrame out = ApplyLabelAxes(LabelAxes::kNegateXY, frame);
  EXPECT_EQ(out.point_mm[0], Eigen::Vector3d(-5, -7, 300));
  EXPECT_EQ(out.point_mm[1], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(ApplyLabelAxes(LabelAxes::kNegateY, frame).point_mm[0], Eigen::Vector3d(5, -7, 300));
  EXPECT_EQ(ApplyLabelAxes(LabelAxes::kNegateX, frame).point_mm[0], Eigen::Vector3d(-5, 7, 300));
}

// Depth is 300 mm on a small square right of and below the principal point, 0 elsewhere;
// the canonical labels lie on that square, so any negation moves them off it.
constexpr int kSquareU0 = 20, kSquareU1 = 27, kSquareV0 = 15, kSquareV1 = 20;
constexpr double kPlaneMm = 300;

std::vector<uint16_t> SquareRaw() {
  const CameraIntrinsics cam = TinyCamera();
  std::vector<uint16_t> raw(cam.width * cam.height, 0);
  for (int v = kSquareV0; v <= kSquareV1; ++v) {
    for (int u = kSquareU0; u <= kSquareU1; ++u) raw[v * cam.width + u] = kPlaneMm;
  }
  return raw;
}

DepthImage SquareDepth() {
  const CameraIntrinsics cam = TinyCamera();
  DepthImage depth(cam.width, cam.height);
  const std::vector<uint16_t> raw = SquareRaw();
  for (size_t i = 0; i < raw.size(); ++i) depth.depth_mm[i] = raw[i];
  return depth;
}

LabelFrame CanonicalSquareLabels(double z = kPlaneMm) {
  const CameraIntrinsics cam = TinyCamera();
  LabelFrame frame;
  for (int i = 0; i < kNumLabelPoints; ++i) {
    frame.point_mm[i] = cam.Unproject(21 + i, 16 + i % 4, z);
    frame.valid[i] = true;
  }
  frame.valid[kPalmPoint] = false;  // invalid points are not tested
  frame.point_mm[kPalmPoint].setZero();
  return frame;
}

class DexterAxesTest : public DexterReaderTest {
 protected:
  // Writes `frames` frames of the square scene with labels in convention `axes`.
  void MakeSquareSequence(const std::string& seq, LabelAxes axes, int frames, double z = kPlaneMm) {
    const fs::path dir = DepthDir(seq);
    const CameraIntrinsics cam = TinyCamera();
    for (int i = 0; i < frames; ++i) {
      WriteDepthPng(dir / ("depth_" + std::to_string(i) + ".png"), cam.width, cam.height,
                    SquareRaw());
    }
    // Negation is its own inverse.
    WritePos3D(LabelFile(seq),
               std::vector<LabelFrame>(frames, ApplyLabelAxes(axes, CanonicalSquareLabels(z))));
  }
};

TEST_F(DexterAxesTest, CheckPicksEachConvention) {
  for (int c = 0; c < 4; ++c) {
    const LabelAxes axes = static_cast<LabelAxes>(c);
    SCOPED_TRACE(LabelAxesName(axes));
    const std::vector<DepthImage> depth(3, SquareDepth());
    const std::vector<LabelFrame> labels(3, ApplyLabelAxes(axes, CanonicalSquareLabels()));
    const AxisCheck check = CheckLabelAxes(depth, labels, TinyCamera());
    EXPECT_EQ(check.chosen, axes);
    EXPECT_TRUE(check.agrees);
    EXPECT_FALSE(check.overridden);
    EXPECT_EQ(check.points_tested, 3 * (kNumLabelPoints - 1));
    for (int other = 0; other < 4; ++other) {
      EXPECT_DOUBLE_EQ(check.agree_fraction[other], other == c ? 1.0 : 0.0) << other;
    }
    // max_frames limits the frames tested.
    EXPECT_EQ(CheckLabelAxes(depth, labels, TinyCamera(), 1).points_tested, kNumLabelPoints - 1);
  }
}

TEST_F(DexterAxesTest, ReadSequenceAppliesTheDetectedConvention) {
  for (int c = 0; c < 4; ++c) {
    const LabelAxes axes = static_cast<LabelAxes>(c);
    SCOPED_TRACE(LabelAxesName(axes));
    const std::string name = std::string("seq_") + LabelAxesName(axes);
    MakeSquareSequence(name, axes, 2);
    const Sequence seq = ReadSequence(root_, name);
    EXPECT_EQ(seq.axis_check.chosen, axes);
    EXPECT_TRUE(seq.axis_check.agrees);
    EXPECT_TRUE(seq.warnings.empty());
    const LabelFrame expected = CanonicalSquareLabels();
    ASSERT_EQ(seq.labels.size(), 2u);
    for (int i = 0; i < kNumLabelPoints; ++i) {
      EXPECT_EQ(seq.labels[1].valid[i], expected.valid[i]);
      EXPECT_LT((seq.labels[1].point_mm[i] - expected.point_mm[i]).norm(), 1e-3) << i;
    }
  }
}

TEST_F(DexterAxesTest, NoConventionAgrees) {
  // Labels 700 mm behind the plane: on the square in the image but not on the depth.
  const std::vector<DepthImage> depth(2, SquareDepth());
  const std::vector<LabelFrame> labels(2, CanonicalSquareLabels(1000));
  const AxisCheck check = CheckLabelAxes(depth, labels, TinyCamera());
  EXPECT_FALSE(check.agrees);
  EXPECT_GT(check.points_tested, 0);
  for (double fraction : check.agree_fraction) EXPECT_EQ(fraction, 0.0);

  MakeSquareSequence("seq", LabelAxes::kAsIs, 2, 1000);
  const Sequence seq = ReadSequence(root_, "seq");
  EXPECT_FALSE(seq.axis_check.agrees);
  ASSERT_EQ(seq.warnings.size(), 1u);
  EXPECT_THAT(seq.warnings[0], HasSubstr("no label axis convention agrees"));
  EXPECT_THAT(seq.warnings[0], HasSubstr("neg-xy 0.00"));
}

TEST_F(DexterAxesTest, NoValidPointsDoesNotAgree) {
  LabelFrame frame = CanonicalSquareLabels();
  frame.valid.fill(false);
  const AxisCheck check = CheckLabelAxes({SquareDepth()}, {frame}, TinyCamera());
  EXPECT_EQ(check.points_tested, 0);
  EXPECT_FALSE(check.agrees);
}

TEST_F(DexterAxesTest, OverrideIsHonoured) {
  MakeSquareSequence("seq", LabelAxes::kAsIs, 2);
  SequenceOptions options;
  options.label_axes = LabelAxes::kNegateX;
  const Sequence seq = ReadSequence(root_, "seq", options);
  EXPECT_TRUE(seq.axis_check.overridden);
  EXPECT_EQ(seq.axis_check.chosen, LabelAxes::kNegateX);
  EXPECT_DOUBLE_EQ(seq.axis_check.agree_fraction[0], 1.0);  // fractions still computed
  EXPECT_DOUBLE_EQ(seq.axis_check.agree_fraction[1], 0.0);
  const LabelFrame canonical = CanonicalSquareLabels();
  EXPECT_NEAR(seq.labels[0].point_mm[0].x(), -canonical.point_mm[0].x(), 1e-3);
  EXPECT_NEAR(seq.labels[0].point_mm[0].y(), canonical.point_mm[0].y(), 1e-3);
  EXPECT_TRUE(seq.warnings.empty());
}

// ---------------------------------------------------------------- hands: left, two

class HandLayoutTest : public DexterAxesTest {
 protected:
  // The square scene's depth, and labels in annotations/<side>/Pos3D.txt per side given.
  fs::path SideLabelFile(const std::string& seq, HandSide side) {
    const fs::path dir = root_ / seq / "annotations" / std::string(HandSideName(side));
    fs::create_directories(dir);
    return dir / "Pos3D.txt";
  }
  void MakeSquareDepth(const std::string& seq, int frames) {
    const CameraIntrinsics cam = TinyCamera();
    for (int i = 0; i < frames; ++i) {
      WriteDepthPng(DepthDir(seq) / ("depth_" + std::to_string(i) + ".png"), cam.width, cam.height,
                    SquareRaw());
    }
  }
  // Labels that differ from CanonicalSquareLabels in a way a test can see (x shifted 1 mm).
  static LabelFrame Shifted(LabelFrame frame, double dx_mm) {
    for (int i = 0; i < kNumLabelPoints; ++i) frame.point_mm[i].x() += dx_mm;
    return frame;
  }
};

TEST_F(HandLayoutTest, LeftHandLayoutReadsBackWithItsSide) {
  MakeSquareDepth("seq", 3);
  WritePos3D(SideLabelFile("seq", HandSide::kLeft),
             std::vector<LabelFrame>(3, CanonicalSquareLabels()));
  const Sequence seq = ReadSequence(root_, "seq");
  ASSERT_EQ(seq.hands.size(), 1u);
  EXPECT_EQ(seq.hands[0].side, HandSide::kLeft);
  EXPECT_EQ(seq.hands[0].file, SideLabelFile("seq", HandSide::kLeft));
  ASSERT_EQ(seq.labels.size(), 3u);
  EXPECT_EQ(seq.hands[0].frames.size(), 3u);
  EXPECT_EQ(seq.labels[2].point_mm[0], seq.hands[0].frames[2].point_mm[0]);
  EXPECT_EQ(seq.axis_check.chosen, LabelAxes::kAsIs);
  EXPECT_TRUE(seq.axis_check.agrees);
  EXPECT_TRUE(seq.warnings.empty());
  EXPECT_TRUE(seq.hands_overlap_px.empty());
}

TEST_F(HandLayoutTest, DexterLayoutIsOneRightHand) {
  MakeSquareSequence("seq", LabelAxes::kAsIs, 2);
  const Sequence seq = ReadSequence(root_, "seq");
  ASSERT_EQ(seq.hands.size(), 1u);
  EXPECT_EQ(seq.hands[0].side, HandSide::kRight);
  EXPECT_EQ(seq.hands[0].file, LabelFile("seq"));
}

TEST_F(HandLayoutTest, TwoHandsReadBackRightFirstWithTheOverlapCounts) {
  MakeSquareDepth("seq", 3);
  WritePos3D(SideLabelFile("seq", HandSide::kLeft),
             std::vector<LabelFrame>(3, Shifted(CanonicalSquareLabels(), 1)));
  WritePos3D(SideLabelFile("seq", HandSide::kRight),
             std::vector<LabelFrame>(3, CanonicalSquareLabels()));
  WriteText(fs::path("seq") / "annotations" / "hands_overlap.txt", "0\n17\r\n250\n");
  const Sequence seq = ReadSequence(root_, "seq");
  ASSERT_EQ(seq.hands.size(), 2u);
  EXPECT_EQ(seq.hands[0].side, HandSide::kRight);
  EXPECT_EQ(seq.hands[1].side, HandSide::kLeft);
  const Eigen::Vector3d right_tip = CanonicalSquareLabels().point_mm[0];
  EXPECT_LT((seq.hands[0].frames[1].point_mm[0] - right_tip).norm(), 1e-3);
  EXPECT_LT((seq.hands[1].frames[1].point_mm[0] - right_tip - Eigen::Vector3d(1, 0, 0)).norm(),
            1e-3);
  // The single-hand labels of a two-hand sequence are the right hand's.
  EXPECT_LT((seq.labels[1].point_mm[0] - right_tip).norm(), 1e-3);
  EXPECT_EQ(seq.hands_overlap_px, (std::vector<int>{0, 17, 250}));
  EXPECT_EQ(seq.axis_check.points_tested, 2 * 3 * (kNumLabelPoints - 1));
  EXPECT_TRUE(seq.warnings.empty());
}

TEST_F(HandLayoutTest, AxisCheckUsesEveryHandsPoints) {
  // The right hand has no valid point: the check must be made on the left hand's.
  MakeSquareDepth("seq", 2);
  LabelFrame none;
  WritePos3D(SideLabelFile("seq", HandSide::kRight), std::vector<LabelFrame>(2, none));
  WritePos3D(
      SideLabelFile("seq", HandSide::kLeft),
      std::vector<LabelFrame>(2, ApplyLabelAxes(LabelAxes::kNegateY, CanonicalSquareLabels())));
  const Sequence seq = ReadSequence(root_, "seq");
  EXPECT_EQ(seq.axis_check.points_tested, 2 * (kNumLabelPoints - 1));
  EXPECT_EQ(seq.axis_check.chosen, LabelAxes::kNegateY);
  EXPECT_TRUE(seq.axis_check.agrees);
}

TEST_F(HandLayoutTest, LabelsInBothLayoutsThrowNamingBothFiles) {
  MakeSquareSequence("seq", LabelAxes::kAsIs, 2);
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    SCOPED_TRACE(HandSideName(side));
    const fs::path side_file = SideLabelFile("seq", side);
    WritePos3D(side_file, std::vector<LabelFrame>(2, CanonicalSquareLabels()));
    const std::string message = DataErrorOf([&] { ReadSequence(root_, "seq"); });
    EXPECT_THAT(message, HasSubstr(LabelFile("seq").string()));
    EXPECT_THAT(message, HasSubstr(side_file.string()));
    fs::remove(side_file);
  }
}

TEST_F(HandLayoutTest, HandLabelCountsThatDifferFromTheDepthWarnNamingTheFile) {
  MakeSquareDepth("seq", 5);
  WritePos3D(SideLabelFile("seq", HandSide::kLeft),
             std::vector<LabelFrame>(4, CanonicalSquareLabels()));
  WritePos3D(SideLabelFile("seq", HandSide::kRight),
             std::vector<LabelFrame>(5, CanonicalSquareLabels()));
  WriteText(fs::path("seq") / "annotations" / "hands_overlap.txt", "1\n2\n3\n4\n5\n6\n");
  const Sequence seq = ReadSequence(root_, "seq");
  EXPECT_EQ(seq.depth_files.size(), 4u);
  EXPECT_EQ(seq.hands[0].frames.size(), 4u);
  EXPECT_EQ(seq.hands[1].frames.size(), 4u);
  EXPECT_EQ(seq.labels.size(), 4u);
  EXPECT_EQ(seq.hands_overlap_px, (std::vector<int>{1, 2, 3, 4}));
  ASSERT_EQ(seq.warnings.size(), 2u);
  EXPECT_THAT(seq.warnings[0],
              HasSubstr("5 depth frames but 4 label frames in " +
                        SideLabelFile("seq", HandSide::kLeft).string() + "; using the first 4"));
  EXPECT_THAT(seq.warnings[1], HasSubstr("5 depth frames but 6 lines in "));
  EXPECT_THAT(seq.warnings[1], HasSubstr("hands_overlap.txt"));
}

TEST_F(HandLayoutTest, BadOverlapFileThrowsNamingFileAndLine) {
  MakeSquareDepth("seq", 3);
  WritePos3D(SideLabelFile("seq", HandSide::kLeft),
             std::vector<LabelFrame>(3, CanonicalSquareLabels()));
  for (const char* bad : {"0\n-3\n1\n", "0\n1.5\n1\n", "0\n\n1\n", "0\nabc\n1\n"}) {
    SCOPED_TRACE(bad);
    const fs::path file = WriteText(fs::path("seq") / "annotations" / "hands_overlap.txt", bad);
    const std::string message = DataErrorOf([&] { ReadSequence(root_, "seq"); });
    EXPECT_THAT(message, HasSubstr(file.string() + ": line 2 (frame 1)"));
  }
}

TEST_F(HandLayoutTest, EmptySideLabelFileThrowsNamingIt) {
  MakeSquareDepth("seq", 2);
  const fs::path file = WriteText(fs::path("seq") / "annotations" / "right" / "Pos3D.txt", "\n");
  EXPECT_THAT(DataErrorOf([&] { ReadSequence(root_, "seq"); }),
              HasSubstr(file.string() + " contains no frames"));
}

TEST_F(HandLayoutTest, LabelsAloneFindTheSideFolders) {
  // No depth: `handtrack score`'s reader lists and reads the single-hand labels.
  WritePos3D(SideLabelFile("only_left", HandSide::kLeft),
             std::vector<LabelFrame>(2, CanonicalSquareLabels()));
  WritePos3D(SideLabelFile("two", HandSide::kLeft),
             std::vector<LabelFrame>(3, Shifted(CanonicalSquareLabels(), 1)));
  WritePos3D(SideLabelFile("two", HandSide::kRight),
             std::vector<LabelFrame>(3, CanonicalSquareLabels()));
  EXPECT_EQ(ListLabelSequences(root_), (std::vector<std::string>{"only_left", "two"}));
  const SequenceLabels left = ReadSequenceLabels(root_, "only_left");
  EXPECT_EQ(left.label_file, SideLabelFile("only_left", HandSide::kLeft));
  EXPECT_EQ(left.labels.size(), 2u);
  const SequenceLabels two = ReadSequenceLabels(root_, "two");
  EXPECT_EQ(two.label_file, SideLabelFile("two", HandSide::kRight));
  EXPECT_EQ(two.labels.size(), 3u);
}

}  // namespace
}  // namespace handtrack::datasets
