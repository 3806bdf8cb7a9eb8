// Two hands in one objective (tracker/other_hand.h): the cross terms' gradients against
// finite differences, the fast objective against the reference, and the data shared
// between the hands by the objective.
#include <gtest/gtest.h>

#include "gradient_check.h"
#include "test_scenes.h"
#include "tracker/objective.h"
#include "tracker/preprocess.h"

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

}  // namespace
}  // namespace handtrack
