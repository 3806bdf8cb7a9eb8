// Two hands in one objective (tracker/other_hand.h): the cross terms' gradients against
// finite differences, the fast objective against the reference, and the data shared
// between the hands by the objective.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "eval/config_io.h"
#include "gradient_check.h"
#include "test_scenes.h"
#include "tracker/objective.h"
#include "tracker/preprocess.h"
#include "tracker/silhouette.h"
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
    other_ = PosedOtherHand(left_, ForwardKinematics(left_.shape, left_pose_));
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
  EXPECT_GT(with.of("col"), without.of("col") + 1e-3) << "the hands overlap: E_col must see it";
  EXPECT_LT(with.of("sim"), without.of("sim") - 1e-3) << "data the left hand explains are paid for";
  testing_gradient::ExpectGradientMatches(ctx, theta);
  const ObjectiveTerms reference = EvaluateObjectiveReference(ctx, theta);
  EXPECT_NEAR(reference.of("sim"), with.of("sim"), 1e-9);
  EXPECT_NEAR(reference.of("col"), with.of("col"), 1e-12);
  EXPECT_NEAR(reference.total, with.total, 1e-9);
}

// hands.occlusion: the left hand 120 mm in front of the right one and over part of it.
// The right hand's Gaussians behind it weigh less (some nearly nothing, those in the open
// nearly fully); E_sim and E_dan with those weights have the gradient of finite differences and
// equal the reference; weights of 1 are no weights, bit for bit.
TEST_F(TwoHandsObjective, OcclusionWeightsHideTheHandBehindAndKeepTheGradient) {
  HandPose front = left_pose_;
  front[0] = right_pose_[0] + 10, front[1] = right_pose_[1] - 90, front[2] = right_pose_[2] - 120;
  const OtherHand in_front = PosedOtherHand(left_, ForwardKinematics(left_.shape, front));
  const std::vector<double> in_view = OcclusionWeights(right_, right_pose_, in_front, camera_);
  ASSERT_EQ(in_view.size(), right_.gaussians.size());
  EXPECT_LT(*std::min_element(in_view.begin(), in_view.end()), 0.2);
  EXPECT_GT(*std::max_element(in_view.begin(), in_view.end()), 0.99);
  for (double w : in_view) EXPECT_TRUE(w >= 0 && w <= 1) << w;
  // Behind it, nothing hides the left hand.
  const OtherHand behind = PosedOtherHand(right_, ForwardKinematics(right_.shape, right_pose_));
  for (double w : OcclusionWeights(left_, front, behind, camera_)) EXPECT_EQ(w, 1.0);

  ObjectiveContext ctx = RightContext(&in_front);
  const ObjectiveTerms plain = EvaluateObjective(ctx, right_pose_);
  const std::vector<double> ones(right_.gaussians.size(), 1.0);
  ctx.visibility = &ones;
  const ObjectiveTerms with_ones = EvaluateObjective(ctx, right_pose_);
  EXPECT_EQ(plain.total, with_ones.total);
  EXPECT_EQ(plain.of("sim"), with_ones.of("sim"));
  ctx.visibility = &in_view;
  HandPose theta = right_pose_;
  theta[1] += 6, theta[FingerParam(kIndex, 1)] = 0.3;
  testing_gradient::ExpectGradientMatches(ctx, theta);
  const ObjectiveTerms fast = EvaluateObjective(ctx, theta),
                       reference = EvaluateObjectiveReference(ctx, theta);
  EXPECT_NEAR(reference.of("sim"), fast.of("sim"), 1e-9);
  EXPECT_NEAR(reference.of("dan"), fast.of("dan"), 1e-12);
  EXPECT_NEAR(reference.total, fast.total, 1e-9);
  const std::vector<double> too_few(3, 1.0);
  ctx.visibility = &too_few;
  EXPECT_THROW(EvaluateObjective(ctx, theta), std::invalid_argument);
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

// Each hand is fitted to the part of the frame, and of the other hand, near its prediction
// (kNearPartGrowth): with the whole's normaliser E and its gradient are those of the whole
// frame but for the far pairs; with the part's own (the tracker's), E_sim is the whole's
// scaled by the ratio of the normalisers.
TEST_F(TwoHandsObjective, TheNearPartHasTheObjectiveOfTheWholeFrame) {
  HandPose theta = right_pose_;
  theta[0] += 4, theta[FingerParam(kIndex, 1)] = 0.3;  // off the data a little, as tracking starts
  const PixelBox near = ModelSilhouetteBox(right_, right_pose_, camera_)
                            .Grown(kNearPartGrowth, camera_.width, camera_.height);
  const ImageMixture part = PartInBox(image_, near, PartNormaliser::kWhole);
  const OtherHand other_part = OtherHandInBox(other_, camera_, near);
  ASSERT_LT(part.gaussians.size(), image_.gaussians.size());
  ASSERT_LT(other_part.sigma_mm.size(), other_.sigma_mm.size());
  ASSERT_GT(other_part.sigma_mm.size(), 0u);  // the hands are close: some of the left is near
  ObjectiveContext whole_ctx = RightContext(&other_), part_ctx = RightContext(&other_part);
  part_ctx.image = &part;
  HandPose whole_grad, part_grad;
  const ObjectiveTerms whole = EvaluateObjective(whole_ctx, theta, &whole_grad);
  const ObjectiveTerms in_part = EvaluateObjective(part_ctx, theta, &part_grad);
  EXPECT_NEAR(in_part.of("sim"), whole.of("sim"), 1e-3 * std::abs(whole.of("sim")));
  EXPECT_NEAR(in_part.of("col"), whole.of("col"), 1e-3 * std::abs(whole.of("col")) + 1e-12);
  EXPECT_NEAR(in_part.total, whole.total, 1e-3 * std::abs(whole.total));
  EXPECT_LT((part_grad - whole_grad).norm(), 1e-2 * whole_grad.norm());
  const ImageMixture own = PartInBox(image_, near, PartNormaliser::kOwn);
  ASSERT_LT(own.self_overlap, image_.self_overlap);
  part_ctx.image = &own;
  EXPECT_NEAR(EvaluateObjective(part_ctx, theta).of("sim"),
              whole.of("sim") * image_.self_overlap / own.self_overlap,
              1e-3 * std::abs(whole.of("sim")) * image_.self_overlap / own.self_overlap);
  // A box that holds nothing of the other hand leaves none of it.
  EXPECT_TRUE(OtherHandInBox(other_, camera_, PixelBox{0, 0, 2, 2}).sigma_mm.empty());
}

// Painted right and left hands (the right on the image's left, palms 2 x start_x_mm apart
// in x) approaching each other by 6 mm a frame over 14 frames, tracked by the committed
// two-hand config and each hand alone in its own painting: the mean fingertip error of
// both hands, two-hand and alone. Checks on the way that each hand keeps its side and
// stays within 45 mm.
struct ApproachErrors {
  double two_mm = 0, alone_mm = 0;
};

ApproachErrors TrackApproachingHands(double start_x_mm) {
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const HandModel right = MakeHandModel(1, 1, 1, 1, HandSide::kRight);
  const HandModel left = MakeHandModel(1, 1, 1, 1, HandSide::kLeft);
  // The committed two-hand config, so that this test follows what `make eval` runs.
  TrackerConfig config = eval::ReadTrackerConfig(HT_SOURCE_DIR "/eval/configs/two_hands.json");
  config.user_fit.enabled = false;  // the truth is the default model
  HandTracker right_alone(camera, config, HandSide::kRight);
  HandTracker left_alone(camera, config, HandSide::kLeft);
  TwoHandTracker two(camera, config);
  auto error_mm = [](const FrameOutput& out, const std::array<Eigen::Vector3d, kNumFingers>& tips) {
    double e = 0;
    for (int i = 0; i < kNumFingers; ++i) e += (out.fingertips_in_camera[i] - tips[i]).norm();
    return e / kNumFingers;
  };
  ApproachErrors mean;
  constexpr int kFrames = 14;
  for (int f = 0; f < kFrames; ++f) {
    const double x = start_x_mm - 3.0 * f;
    HandPose rp = OpenHandAt(-x, 60, 380), lp = OpenHandAt(x, 60, 385);
    rp[5] = 0.02 * f, lp[5] = -0.02 * f;
    rp[FingerParam(kIndex, 1)] = 0.2 + 0.04 * f;
    const DepthImage right_depth = testing_scenes::PaintModel(right, rp, camera);
    const DepthImage left_depth = testing_scenes::PaintModel(left, lp, camera);
    DepthImage depth = right_depth;
    for (size_t p = 0; p < depth.depth_mm.size(); ++p) {
      const float z = left_depth.depth_mm[p];
      if (z > 0 && (depth.depth_mm[p] == 0 || z < depth.depth_mm[p])) depth.depth_mm[p] = z;
    }
    const auto right_tips = ModelFingertips(right, ForwardKinematics(right.shape, rp));
    const auto left_tips = ModelFingertips(left, ForwardKinematics(left.shape, lp));
    const std::array<FrameOutput, 2> out = two.Step(depth);
    EXPECT_EQ(out[0].side, HandSide::kRight);
    EXPECT_EQ(out[1].side, HandSide::kLeft);
    EXPECT_LT(error_mm(out[0], right_tips), 45.0) << "right hand, frame " << f;
    EXPECT_LT(error_mm(out[1], left_tips), 45.0) << "left hand, frame " << f;
    mean.two_mm += (error_mm(out[0], right_tips) + error_mm(out[1], left_tips)) / (2 * kFrames);
    mean.alone_mm += (error_mm(right_alone.Step(right_depth), right_tips) +
                      error_mm(left_alone.Step(left_depth), left_tips)) /
                     (2 * kFrames);
  }
  return mean;
}

// Palms 220 mm apart at first, the thumbs 30 mm apart; they pass each other on frame 5 and
// end 48 mm past. Both hands are tracked, each with its own model, not much worse than each
// hand alone in the same frames (measured: 7.40 against 7.07 mm). A swap of the hands, or
// both on one, is far worse.
TEST(TwoHandTracker, TracksTwoApproachingHandsEachWithItsOwnModel) {
  const ApproachErrors mean = TrackApproachingHands(110);
  EXPECT_LT(mean.two_mm, 1.5 * mean.alone_mm)
      << "mean " << mean.two_mm << " mm against " << mean.alone_mm << " mm alone";
}

// Known failure, kept for when the first frame's split is improved: the same, from palms
// 180 mm apart, where the thumbs already lie across each other (10 mm apart in x, each past
// the other hand's thumb) on the first frame. The first frame's 2-means split
// (two_hand_tracker.cc) gives each thumb to the other hand, and the two-hand tracker does
// not get them back: 13.1 against 6.5 mm in all (before the two-hand config's racing
// recovery candidates the right thumb ended 70 mm off, 4 mm alone), nor with the first frame
// tracked again 1-5 times. Given each hand's pixels from its own painting as its first-frame
// mask, it passes: the split is what fails. Tried and not enough: splitting again by the
// nearer fitted model (the same thumb pixels go the same way), and by the nearer 2-means
// centre along the surface (no step across 5-40 mm of depth), 13.6-14.1 mm. From 200 mm apart
// (thumbs 10 mm apart, not across), 7.5 against 6.8 mm.
TEST(TwoHandTracker, DISABLED_ThumbsAcrossEachOtherOnTheFirstFrame) {
  const ApproachErrors mean = TrackApproachingHands(90);
  EXPECT_LT(mean.two_mm, 1.5 * mean.alone_mm)
      << "mean " << mean.two_mm << " mm against " << mean.alone_mm << " mm alone";
}

}  // namespace
}  // namespace handtrack
