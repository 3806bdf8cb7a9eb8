// The tracker on real frames of other sensors (tests/data/real_frames, PROVENANCE.md
// there): the files read as they should, and the first-frame path (rest-pose hypotheses,
// user-model fit, iterations) finds the hand on every frame, with each sensor's
// tracker.json. The masks and the NYU label are only used here, for scoring.
//
// The floors are guards, not targets: they sit well below what the tracker measured when
// they were set (results/real_frames/report.md) and above what the control scores, the
// default model's rest pose at the hand blob's centroid, so that a tracker which stops
// fitting fails them.
#include "eval/real_frames.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "datasets/depth_format.h"
#include "datasets/depth_png.h"
#include "datasets/png_io.h"
#include "datasets/real_frames.h"
#include "test_files.h"
#include "tracker/silhouette.h"

namespace handtrack::eval {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;
using testing_files::DataErrorOf;

const fs::path kRoot = fs::path(HT_TEST_DATA_DIR) / "real_frames";

// Silhouette IoU of the model's hand (without its forearm Gaussians) against mask.png on
// the 8 SR300 frames, measured 0.503-0.667 (mean 0.570) with the settings of
// sr300/tracker.json, since init.palm_away's two sides compete after the first frame's
// full iterations (0.395-0.667, mean 0.555, before; the floors were 0.35 and 0.50); the
// control scores 0.271-0.403 (mean 0.368).
constexpr double kSr300FrameIouFloor = 0.45;
constexpr double kSr300MeanIouFloor = 0.52;
// The side of the hand facing the camera (facing.txt) as labelled on 7 of the 8 SR300
// frames when this floor was set (wrong on frame 2: the thumb on the wrong side; before
// the sides competed after the full iterations, on 6, wrong on frames 4 and 6).
constexpr int kSr300FacingFloor = 7;
// NYU frame 1: mean fingertip distance to the label's fingertip joints, measured 17.4 mm.
constexpr double kNyuTipErrorCeilingMm = 25;

class RealFramesTest : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    sensors_ = new std::vector<datasets::RealSensor>(datasets::ReadRealFrames(kRoot));
    scores_ = new std::vector<RealFrameScore>(TrackRealFrames(*sensors_, TrackerConfig{}));
  }
  static void TearDownTestSuite() {
    delete sensors_;
    delete scores_;
  }

  static const datasets::RealSensor& Sensor(const std::string& name) {
    for (const auto& s : *sensors_)
      if (s.name == name) return s;
    throw std::runtime_error("no sensor " + name);
  }
  static std::vector<const RealFrameScore*> Scores(const std::string& sensor) {
    std::vector<const RealFrameScore*> out;
    for (const auto& s : *scores_)
      if (s.sensor == sensor) out.push_back(&s);
    return out;
  }

  static std::vector<datasets::RealSensor>* sensors_;
  static std::vector<RealFrameScore>* scores_;
};

std::vector<datasets::RealSensor>* RealFramesTest::sensors_ = nullptr;
std::vector<RealFrameScore>* RealFramesTest::scores_ = nullptr;

TEST_F(RealFramesTest, ReadsEverySensorWithItsCameraAndDepthFormat) {
  ASSERT_EQ(sensors_->size(), 4u);
  const auto& sr300 = Sensor("sr300");
  ASSERT_EQ(sr300.frames.size(), 8u);
  EXPECT_EQ(sr300.camera.camera.width, 320);
  EXPECT_DOUBLE_EQ(sr300.camera.camera.fx, 287.26);
  for (const auto& f : sr300.frames) {
    EXPECT_EQ(f.mask.size(), 320u * 240u) << f.name;
    // facing.txt: the back of frames 5, 7 and 8 faces the camera, the palm of the others.
    ASSERT_TRUE(f.palm_faces_camera.has_value()) << f.name;
    EXPECT_EQ(*f.palm_faces_camera, f.name != "5" && f.name != "7" && f.name != "8") << f.name;
  }
  const auto& sr305 = Sensor("sr305");
  EXPECT_EQ(sr305.camera.depth.unit_mm, 0.125);
  EXPECT_EQ(sr305.frames.size(), 4u);
  const auto& nyu = Sensor("nyu");
  EXPECT_EQ(nyu.camera.depth.encoding, datasets::DepthEncoding::kNyuRgb);
  ASSERT_EQ(nyu.frames.size(), 1u);
  ASSERT_TRUE(nyu.frames[0].nyu_joints.has_value());
  ASSERT_TRUE(nyu.tracker_config.has_value());
  EXPECT_EQ(SensorConfig(nyu, TrackerConfig{}).preprocess.near_mm, 600);
  EXPECT_EQ(Sensor("hands17").camera.camera.height, 480);
}

TEST_F(RealFramesTest, DepthIsDecodedInMillimetres) {
  // Where the hand is, as the raw files say: SR305 codes x 0.125; NYU (G << 8) | B, e.g.
  // 731 mm at the little fingertip joint's pixel (u 169, v 200; label d 736.4).
  const auto& nyu = Sensor("nyu").frames[0];
  EXPECT_EQ(nyu.depth.at(169, 200), 731.f);
  int valid = 0;
  double sum = 0;
  for (const float d : Sensor("sr305").frames[0].depth.depth_mm) {
    if (d > 0) ++valid, sum += d;
  }
  ASSERT_GT(valid, 10000);
  EXPECT_GT(sum / valid, 500);  // the body, 0.5-1 m away (in raw units it would be 8x)
  EXPECT_LT(sum / valid, 1000);
}

TEST_F(RealFramesTest, Sr300SilhouetteIouFloorOnEveryFrame) {
  const auto scores = Scores("sr300");
  ASSERT_EQ(scores.size(), 8u);
  double mean = 0, control_mean = 0;
  for (const RealFrameScore* s : scores) {
    ASSERT_TRUE(s->mask_iou && s->control_mask_iou) << s->frame;
    EXPECT_FALSE(s->lost) << s->frame;
    EXPECT_GE(*s->mask_iou, kSr300FrameIouFloor) << "frame " << s->frame;
    mean += *s->mask_iou / scores.size();
    control_mean += *s->control_mask_iou / scores.size();
  }
  EXPECT_GE(mean, kSr300MeanIouFloor);
  // The floor means something: a rest pose sitting on the hand blob stays below it.
  EXPECT_LT(control_mean, kSr300MeanIouFloor);
}

TEST_F(RealFramesTest, Sr300FacingTheCameraAsLabelled) {
  int right = 0;
  for (const RealFrameScore* s : Scores("sr300")) {
    ASSERT_TRUE(s->palm_faces_camera.has_value()) << s->frame;
    right += *s->palm_faces_camera == s->model_palm_faces_camera;
  }
  EXPECT_GE(right, kSr300FacingFloor);
}

// (Of single frames it reaches 0.36, above kSr300FrameIouFloor: that floor only guards
// against a regression.)
TEST_F(RealFramesTest, Sr300RestPoseAtTheImageCentreScoresBelowTheMeanFloor) {
  const auto& sr300 = Sensor("sr300");
  const HandModel model = MakeHandModel();
  double mean = 0;
  for (const auto& frame : sr300.frames) {
    HandPose theta = HandPose::Zero();
    theta.head<3>() = Eigen::Vector3d(0, 0, 450) - PalmCentreInHand(model);
    mean += HandMaskIoU(model, theta, sr300.camera.camera, frame.mask) / sr300.frames.size();
  }
  EXPECT_LT(mean, kSr300MeanIouFloor);
}

TEST_F(RealFramesTest, OtherSensorsFindTheHand) {
  for (const std::string sensor : {"sr305", "nyu", "hands17"}) {
    const auto scores = Scores(sensor);
    ASSERT_FALSE(scores.empty()) << sensor;
    for (const RealFrameScore* s : scores) {
      const std::string what = sensor + "/" + s->frame;
      EXPECT_FALSE(s->lost) << what;
      EXPECT_GE(s->image_gaussians, 30) << what;
      EXPECT_TRUE(s->tips_in_image) << what;
      // In the depth range (its cut is what the tracker saw), with 25 mm to spare: tips
      // of the SR305 frames measured up to 596 mm against the 600 mm cut.
      for (int f = 0; f < kNumFingers; ++f) {
        EXPECT_GE(s->tips_mm[f].z(), s->near_mm - 25) << what << " finger " << f;
        EXPECT_LE(s->tips_mm[f].z(), s->far_mm + 25) << what << " finger " << f;
      }
      // At least four of the five fingertips lie on measured depth (measured: all five on
      // each of these frames; the thumb of sr305/230536_090 only just, at the hand's edge).
      EXPECT_GE(s->tips_on_data, 4) << what;
    }
  }
}

TEST_F(RealFramesTest, NyuFingertipsNearTheLabel) {
  const auto scores = Scores("nyu");
  ASSERT_EQ(scores.size(), 1u);
  ASSERT_TRUE(scores[0]->nyu.has_value());
  const NyuTipScore& nyu = *scores[0]->nyu;
  EXPECT_LT(nyu.mean_error_mm, kNyuTipErrorCeilingMm);
  // The label's tips unprojected: fingers up, thumb on the image's right (index side).
  EXPECT_LT(nyu.label_mm[2].y(), nyu.label_mm[4].y());  // middle tip above the little one
  EXPECT_GT(nyu.label_mm[0].x(), nyu.label_mm[1].x());  // thumb right of the index
  // The control's fingertips are far off: the ceiling is not met by sitting on the hand.
  const auto& sensor = Sensor("nyu");
  const TrackerConfig config = SensorConfig(sensor, TrackerConfig{});
  const HandModel model = MakeHandModel();
  const HandPose control = RestPoseOnBlob(sensor.frames[0].depth, sensor.camera.camera,
                                          config.preprocess.near_mm, config.preprocess.far_mm);
  const auto tips = ModelFingertips(model, ForwardKinematics(model.shape, control));
  double control_error = 0;
  for (int f = 0; f < kNumFingers; ++f) control_error += (tips[f] - nyu.label_mm[f]).norm() / 5;
  EXPECT_GT(control_error, kNyuTipErrorCeilingMm);
}

// ---------------------------------------------------------------- file errors

class RealFramesFilesTest : public testing::Test {
 protected:
  fs::path Write(const fs::path& relative, const std::string& text) {
    return folder_.Write(relative, text);
  }
  const testing_files::TempFolder folder_{"real_frames_test"};
  const fs::path root_ = folder_.path();
};

TEST_F(RealFramesFilesTest, NyuJointFileErrorsNameTheFile) {
  std::string line;
  for (int j = 0; j < 14; ++j) line += "100.5 200.25 750 ";
  const fs::path good = Write("good.txt", line + "\n");
  const datasets::NyuJointsUvd joints = datasets::ReadNyuJointsUvd(good);
  EXPECT_DOUBLE_EQ(joints[13].y(), 200.25);
  for (const auto& [text, expected] : std::vector<std::pair<std::string, std::string>>{
           {"1 2 3", "expected 42 numbers"},
           {line + "7", "got 43"},
           {"abc" + line.substr(5), "cannot parse \"abc"},
           {"100 200 -5 " + line.substr(18), "joint 0 has depth -5"}}) {
    const fs::path file = Write("bad.txt", text);
    const std::string message = DataErrorOf([&] { datasets::ReadNyuJointsUvd(file); });
    EXPECT_THAT(message, HasSubstr(file.string())) << text;
    EXPECT_THAT(message, HasSubstr(expected)) << text;
  }
  EXPECT_THAT(DataErrorOf([&] { datasets::ReadNyuJointsUvd(root_ / "none.txt"); }),
              HasSubstr("none.txt"));
}

TEST_F(RealFramesFilesTest, FacingFileIsPalmOrBack) {
  EXPECT_TRUE(datasets::ReadPalmFacesCamera(Write("palm.txt", "palm\n")));
  EXPECT_FALSE(datasets::ReadPalmFacesCamera(Write("back.txt", " back ")));
  for (const std::string text : {"", "palms", "palm back", "Palm"}) {
    const fs::path file = Write("bad.txt", text);
    const std::string message = DataErrorOf([&] { datasets::ReadPalmFacesCamera(file); });
    EXPECT_THAT(message, HasSubstr(file.string())) << text;
    EXPECT_THAT(message, HasSubstr("\"palm\" or \"back\"")) << text;
  }
}

TEST_F(RealFramesFilesTest, LayoutErrorsNameTheFolderOrFile) {
  EXPECT_THAT(DataErrorOf([&] { datasets::ReadRealFrames(root_); }), HasSubstr("no sensor folder"));
  Write("cam/camera.json",
        R"({"fx": 30, "fy": 30, "cx": 16, "cy": 12, "width": 32, "height": 24})");
  EXPECT_THAT(DataErrorOf([&] { datasets::ReadRealFrames(root_); }), HasSubstr("no frame folder"));
  const fs::path png = Write("cam/1/depth.png", "not a png");
  EXPECT_THAT(DataErrorOf([&] { datasets::ReadRealFrames(root_); }), HasSubstr(png.string()));
  datasets::WriteDepthPng(png, 32, 24, std::vector<uint16_t>(32 * 24, 400));
  const fs::path mask = root_ / "cam/1/mask.png";
  datasets::WritePng(mask, 16, 12, 1, 8, std::vector<uint16_t>(16 * 12, 255));
  std::string message = DataErrorOf([&] { datasets::ReadRealFrames(root_); });
  EXPECT_THAT(message, HasSubstr(mask.string()));
  EXPECT_THAT(message, HasSubstr("16x12"));
  datasets::WritePng(mask, 32, 24, 1, 8, std::vector<uint16_t>(32 * 24, 255));
  ASSERT_EQ(datasets::ReadRealFrames(root_).at(0).frames.at(0).mask.size(), 32u * 24u);
  Write("cam/camera.json",
        R"({"fx": 30, "fy": 30, "cx": 16, "cy": 12, "width": 32, "height": 24,
            "depth_encoding": "rgb"})");
  EXPECT_THAT(DataErrorOf([&] { datasets::ReadRealFrames(root_); }), HasSubstr("camera.json"));
}

}  // namespace
}  // namespace handtrack::eval
