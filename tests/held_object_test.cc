// A held object (tracker/held_object.h): the data of a ball painted in front of the palm of
// the tracker's own hand model, and nothing of the hand alone; the object moves with the
// palm; and a tracker given the ball keeps it, a tracker given the hand alone finds none.
#include "tracker/held_object.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_scenes.h"
#include "tracker/tracker.h"

namespace handtrack {
namespace {

using testing_scenes::OpenHandAt;

class HeldObjectTest : public testing::Test {
 protected:
  // The palm's centre in the camera frame (held_object.h's), at theta.
  Eigen::Vector3d PalmCentre(const HandPose& theta) const {
    return ForwardKinematics(model_.shape, theta).camera_from_bone[kPalmBone] *
           (0.5 * model_.shape.fingers[kMiddle].base_in_hand);
  }
  // The hand at theta with, when ball_mm > 0, a ball of that radius whose centre is
  // ball_mm + 15 mm in front of the palm's centre (towards the camera).
  DepthImage Scene(const HandPose& theta, double ball_mm) const {
    DepthImage depth = testing_scenes::PaintModel(model_, theta, camera_);
    if (ball_mm <= 0) return depth;
    const Eigen::Vector3d c = PalmCentre(theta) - Eigen::Vector3d(0, 0, ball_mm + 15);
    for (int v = 0; v < camera_.height; ++v) {
      for (int u = 0; u < camera_.width; ++u) {
        const Eigen::Vector3d dir = camera_.Unproject(u, v, 1).normalized();
        const double b = dir.dot(c), disc = b * b - (c.squaredNorm() - ball_mm * ball_mm);
        if (disc < 0) continue;
        const float z = static_cast<float>((b - std::sqrt(disc)) * dir.z());
        if (depth.at(u, v) == 0 || z < depth.at(u, v)) depth.at(u, v) = z;
      }
    }
    return depth;
  }
  ImageMixture Mixture(const DepthImage& depth) const {
    return BuildImageMixture(FilterDepth(depth, options_.preprocess), camera_, options_.preprocess);
  }

  const CameraIntrinsics camera_ = Senz3dIntrinsics();
  const HandModel model_ = MakeHandModel();
  const TrackerConfig options_;
  const HandPose theta_ = OpenHandAt(0, 60, 380);
};

TEST_F(HeldObjectTest, FindsTheBallInThePalmAndNothingOfTheHandAlone) {
  const HeldObject ball =
      FindHeldObject(model_, theta_, Mixture(Scene(theta_, 30)), camera_, options_.held);
  ASSERT_GT(ball.centre_in_palm.size(), 10u);
  ASSERT_EQ(ball.sigma_mm.size(), ball.centre_in_palm.size());
  const Eigen::Vector3d palm_centre = 0.5 * model_.shape.fingers[kMiddle].base_in_hand;
  for (size_t k = 0; k < ball.centre_in_palm.size(); ++k) {
    const Eigen::Vector3d& p = ball.centre_in_palm[k];
    EXPECT_LE((p - palm_centre).norm(), options_.held.radius_mm);
    EXPECT_LT(p.z(), -options_.held.front_mm);  // in front of the palm's inner side
    EXPECT_GT(ball.sigma_mm[k], 0);
  }
  // The hand alone: its own model explains all of it.
  EXPECT_TRUE(
      FindHeldObject(model_, theta_, Mixture(Scene(theta_, 0)), camera_, options_.held).empty());
  HeldObjectOptions off = options_.held;
  off.radius_mm = 0;
  EXPECT_TRUE(FindHeldObject(model_, theta_, Mixture(Scene(theta_, 30)), camera_, off).empty());
}

TEST_F(HeldObjectTest, MovesWithThePalm) {
  const HeldObject ball =
      FindHeldObject(model_, theta_, Mixture(Scene(theta_, 30)), camera_, options_.held);
  ASSERT_FALSE(ball.empty());
  const Eigen::Isometry3d palm =
      ForwardKinematics(model_.shape, theta_).camera_from_bone[kPalmBone];
  const OtherHand here = ball.Posed(palm);
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.translate(Eigen::Vector3d(20, -10, 5));
  moved.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const OtherHand there = ball.Posed(moved * palm);
  ASSERT_EQ(there.centre_in_camera.size(), here.centre_in_camera.size());
  for (size_t k = 0; k < here.centre_in_camera.size(); ++k) {
    EXPECT_LT((there.centre_in_camera[k] - moved * here.centre_in_camera[k]).norm(), 1e-9);
    EXPECT_EQ(there.sigma_mm[k], ball.sigma_mm[k]);
  }
}

// The tracker finds the ball on the first frame of a hand holding it and keeps tracking the
// hand that moves with it; without the ball it finds none.
TEST_F(HeldObjectTest, TheTrackerKeepsTheBallOfTheFirstFrame) {
  TrackerConfig config;
  config.hands.side = "right";
  // A painting of the model's spheres fits its 1-sigma disks less well than a rendered
  // hand: the first fit's silhouette IoU is 0.56 here for the hand alone, 0.38 with the
  // ball, under the default held.min_iou (0.6), which then finds no object (below).
  config.held.min_iou = 0;
  for (const double ball_mm : {30.0, 0.0}) {
    Tracker tracker(camera_, config);
    double worst_mm = 0;
    for (int f = 0; f < 8; ++f) {
      const HandPose theta = OpenHandAt(3.0 * f, 60, 380);
      const FrameOutput out = tracker.Step(Scene(theta, ball_mm));
      const auto truth = ModelFingertips(model_, ForwardKinematics(model_.shape, theta));
      double mean = 0;
      for (int i = 0; i < kNumFingers; ++i)
        mean += (out.fingertips_in_camera[i] - truth[i]).norm() / kNumFingers;
      worst_mm = std::max(worst_mm, mean);
    }
    // (With the ball the first frame is already some 17 mm off, with or without the
    // object: the bound is loose there.)
    if (ball_mm > 0) {
      EXPECT_GT(tracker.held_object_gaussians(), 10);
      EXPECT_LT(worst_mm, 30.0);
    } else {
      EXPECT_EQ(tracker.held_object_gaussians(), 0);
      EXPECT_LT(worst_mm, 12.0);
    }
  }
  // A first fit below held.min_iou finds none: a fit gone wrong leaves hand data unexplained.
  TrackerConfig strict_config;
  strict_config.hands = config.hands;
  Tracker strict(camera_, strict_config);
  strict.Step(Scene(theta_, 30));
  EXPECT_EQ(strict.held_object_gaussians(), 0);
}

TEST(HeldObjectOptions, AreChecked) {
  TrackerConfig c;
  EXPECT_EQ(c.held.radius_mm, 90);
  EXPECT_TRUE(SetConfigField(c, "held.radius_mm", "0"));
  EXPECT_FALSE(c.Check().has_value());
  for (const auto& [key, value] :
       {std::pair{"held.radius_mm", "-1"}, std::pair{"held.front_mm", "-5"}}) {
    TrackerConfig bad;
    EXPECT_TRUE(SetConfigField(bad, key, value));
    ASSERT_TRUE(bad.Check().has_value()) << key << " = " << value;
    EXPECT_NE(bad.Check()->find(key), std::string::npos) << *bad.Check();
  }
}

}  // namespace
}  // namespace handtrack
