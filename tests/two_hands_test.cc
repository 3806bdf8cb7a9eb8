// Two hands in one objective (tracker/other_hand.h): the cross terms' gradients against
// finite differences, the fast objective against the reference, and the data shared
// between the hands by the objective.
#include <gtest/gtest.h>

#include "gradient_check.h"
#include "test_scenes.h"
#include "tracker/objective.h"
#include "tracker/preprocess.h"
#include "tracker/two_hand_tracker.h"

namespace handtrack {
namespace {

using testing_scenes::OpenHandAt;

// A right and a left hand side by side and close (their fingers 10-20 mm apart in x), both
// painted into one frame.
class TwoHandsObjective : public testing::Test {
 protected:
  void SetUp() override {
    right_pose_ = OpenHandAt(45, 60, 380);
    left_pose_ = OpenHandAt(-45, 60, 390);
    DepthImage depth = testing_scenes::PaintModel(right_, right_pose_, camera_);
    const DepthImage left = testing_scenes::PaintModel(left_, left_pose_, camera_);
    for (size_t p = 0; p < depth.depth_mm.size(); ++p) {
      const float z = left.depth_mm[p];
      if (z > 0 && (depth.depth_mm[p] == 0 || z < depth.depth_mm[p])) depth.depth_mm[p] = z;
    }
    image_ = BuildImageMixture(FilterDepth(depth, {}), camera_, {});
    other_ = PosedOtherHand(left_, left_pose_);
  }

  ObjectiveContext RightContext(const OtherHand* other) const {
    ObjectiveContext ctx{&image_,
                         &camera_,
                         &right_,
                         &options_,
                         ModelSelfOverlap(right_, options_.collision_sigma_scale),
                         {},
                         {}};
    ctx.other_hand = other;
    return ctx;
  }

  const CameraIntrinsics camera_ = Senz3dIntrinsics();
  const HandModel right_ = MakeHandModel(1, 1, 1, 1, HandSide::kRight);
  const HandModel left_ = MakeHandModel(1, 1, 1, 1, HandSide::kLeft);
  const ObjectiveOptions options_;
  HandPose right_pose_, left_pose_;
  ImageMixture image_;
  OtherHand other_;
};

TEST_F(TwoHandsObjective, GradientWithTheOtherHandMatchesFiniteDifferences) {
  const ObjectiveContext ctx = RightContext(&other_);
  HandPose theta = right_pose_;
  theta[0] -= 38, theta[2] += 4, theta[5] += 0.1;  // into the left hand: both cross terms act
  theta[FingerParam(kThumb, 0)] = 0.4;
  const ObjectiveTerms with = EvaluateObjective(ctx, theta);
  const ObjectiveTerms without = EvaluateObjective(RightContext(nullptr), theta);
  EXPECT_GT(with.col, without.col + 1e-3) << "the hands overlap: E_col must see it";
  EXPECT_LT(with.sim, without.sim - 1e-3) << "data the left hand explains are paid for";
  testing_gradient::ExpectGradientMatches(ctx, theta);
  const ObjectiveTerms reference = EvaluateObjectiveReference(ctx, theta);
  EXPECT_NEAR(reference.sim, with.sim, 1e-9);
  EXPECT_NEAR(reference.col, with.col, 1e-12);
  EXPECT_NEAR(reference.total, with.total, 1e-9);
}

// The data are shared by the objective: without the other hand, the right model placed on
// the left hand's data scores nearly as well as on its own; with it, that data is the
// left hand's, and the right model's own place wins by far more.
TEST_F(TwoHandsObjective, DataTheOtherHandExplainsDoNotPayTwice) {
  HandPose on_left = left_pose_;
  on_left[FingerParam(kThumb, 0)] = right_pose_[FingerParam(kThumb, 0)];
  const auto margin = [&](const OtherHand* other) {
    const ObjectiveContext ctx = RightContext(other);
    return EvaluateObjective(ctx, right_pose_).total - EvaluateObjective(ctx, on_left).total;
  };
  EXPECT_GT(margin(&other_), margin(nullptr) + 0.1);
}

// Painted right and left hands (the right on the image's left), apart on the first frame,
// then approaching until their fingers are 10 mm apart: both are tracked, each about as
// well as one hand alone.
TEST(TwoHandTracker, TracksTwoApproachingHandsEachWithItsOwnModel) {
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const HandModel right = MakeHandModel(1, 1, 1, 1, HandSide::kRight);
  const HandModel left = MakeHandModel(1, 1, 1, 1, HandSide::kLeft);
  TrackerConfig config;
  config.user_fit.enabled = false;  // the truth is the default model
  if (getenv("HT_NOREC")) config.recovery.enabled = false;
  TwoHandTracker tracker(camera, config);
  double worst_mm = 0;
  for (int f = 0; f < 14; ++f) {
    const double x = 110 - 4.0 * f;  // the wrists 220 mm apart, then 116 mm
    HandPose rp = OpenHandAt(-x, 60, 380), lp = OpenHandAt(x, 60, 385);
    rp[5] = 0.02 * f, lp[5] = -0.02 * f;
    rp[FingerParam(kIndex, 1)] = 0.2 + 0.04 * f;
    DepthImage depth = testing_scenes::PaintModel(right, rp, camera);
    const DepthImage l = testing_scenes::PaintModel(left, lp, camera);
    for (size_t p = 0; p < depth.depth_mm.size(); ++p) {
      if (l.depth_mm[p] > 0 && (depth.depth_mm[p] == 0 || l.depth_mm[p] < depth.depth_mm[p]))
        depth.depth_mm[p] = l.depth_mm[p];
    }
    const std::array<FrameOutput, 2> out = tracker.Step(depth);
    EXPECT_EQ(out[0].side, HandSide::kRight);
    EXPECT_EQ(out[1].side, HandSide::kLeft);
    const auto rt = ModelFingertips(right, ForwardKinematics(right.shape, rp));
    const auto lt = ModelFingertips(left, ForwardKinematics(left.shape, lp));
    double er = 0, el = 0;
    for (int i = 0; i < kNumFingers; ++i) {
      er += (out[0].fingertips_in_camera[i] - rt[i]).norm() / kNumFingers;
      el += (out[1].fingertips_in_camera[i] - lt[i]).norm() / kNumFingers;
    }
    if (getenv("HT_DBG")) fprintf(stderr, "f%d R %.1f iou %.2f rec %d/%d sim %.3f | L %.1f iou %.2f rec %d/%d sim %.3f\n", f, er, out[0].diagnostics.silhouette_iou, out[0].diagnostics.recovery_tried, out[0].diagnostics.reinitialised, out[0].diagnostics.terms.sim, el, out[1].diagnostics.silhouette_iou, out[1].diagnostics.recovery_tried, out[1].diagnostics.reinitialised, out[1].diagnostics.terms.sim);
    EXPECT_LT(er, 15.0) << "right hand, frame " << f;
    EXPECT_LT(el, 15.0) << "left hand, frame " << f;
    worst_mm = std::max({worst_mm, er, el});
  }
  RecordProperty("worst_mm", std::to_string(worst_mm));
}

}  // namespace
}  // namespace handtrack
