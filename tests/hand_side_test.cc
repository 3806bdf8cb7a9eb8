// The left hand model is the mirror image of the right one (hand_skeleton.h): its
// Gaussians, fingertips and joint axes, pose by pose, and its joint limits mean the same
// anatomical range.
#include <gtest/gtest.h>

#include <random>

#include "gradient_check.h"
#include "test_scenes.h"
#include "tracker/hand_model.h"
#include "tracker/objective.h"
#include "tracker/preprocess.h"

namespace handtrack {
namespace {

// A random pose within the joint limits, wrist at 350 mm, turned anyhow.
HandPose RandomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1), angle(-1.5, 1.5);
  HandPose theta = HandPose::Zero();
  theta.head<3>() = Eigen::Vector3d(angle(rng) * 40, angle(rng) * 40, 350);
  theta.segment<3>(3) = Eigen::Vector3d(angle(rng), angle(rng), angle(rng));
  const auto& limits = JointLimits();
  for (int p = kNumGlobalParams; p < kNumPoseParams; ++p)
    theta[p] = limits[p].lo_rad + unit(rng) * (limits[p].hi_rad - limits[p].lo_rad);
  return theta;
}

// A point in the hand frame of `theta`.
Eigen::Vector3d InHand(const HandPose& theta, const Eigen::Vector3d& p_in_camera) {
  return GlobalRotation(theta).transpose() * (p_in_camera - theta.head<3>());
}

const Eigen::Vector3d kMirror(-1, 1, 1);  // the hand frame's x negated

TEST(LeftHand, EveryGaussianIsTheRightHandsMirrorImageInEveryPose) {
  const HandModel right = MakeHandModel(1.1, 0.9, 1.05, 1.1, HandSide::kRight);
  const HandModel left = MakeHandModel(1.1, 0.9, 1.05, 1.1, HandSide::kLeft);
  ASSERT_EQ(right.gaussians.size(), left.gaussians.size());
  EXPECT_EQ(left.shape.side, HandSide::kLeft);
  EXPECT_EQ(right.tip_gaussian, left.tip_gaussian);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const HandPose theta = RandomPose(rng);
    const SkeletonPose pr = ForwardKinematics(right.shape, theta);
    const SkeletonPose pl = ForwardKinematics(left.shape, theta);
    const auto cr = GaussianCentres(right, pr), cl = GaussianCentres(left, pl);
    for (size_t j = 0; j < cr.size(); ++j) {
      EXPECT_EQ(right.gaussians[j].sigma_mm, left.gaussians[j].sigma_mm);
      EXPECT_EQ(right.gaussians[j].finger, left.gaussians[j].finger);
      const Eigen::Vector3d mirrored = InHand(theta, cr[j]).cwiseProduct(kMirror);
      EXPECT_LT((InHand(theta, cl[j]) - mirrored).norm(), 1e-9) << "Gaussian " << j;
    }
    for (int f = 0; f < kNumFingers; ++f) {
      const Eigen::Vector3d mirrored = InHand(theta, pr.tip_in_camera[f]).cwiseProduct(kMirror);
      EXPECT_LT((InHand(theta, pl.tip_in_camera[f]) - mirrored).norm(), 1e-9) << "finger " << f;
    }
  }
}

// Positive abduction turns a finger towards the thumb and positive flexion towards the palm
// on both hands: the joint limits (shared) bound the same anatomical range.
TEST(LeftHand, JointsTurnTheSameAnatomicalWayOnBothSides) {
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    SCOPED_TRACE(HandSideName(side));
    const HandModel model = MakeHandModel(1, 1, 1, 1, side);
    const HandPose rest = HandPose::Zero();
    const SkeletonPose at = ForwardKinematics(model.shape, rest);
    const Eigen::Vector3d thumb_side = at.tip_in_camera[kThumb] - at.tip_in_camera[kLittle];
    EXPECT_GT(thumb_side.x() * MirrorSign(side), 0) << "the thumb lies towards +x on a right hand";
    for (int f = kIndex; f <= kLittle; ++f) {
      HandPose theta = rest;
      theta[FingerParam(f, 0)] = 0.2;
      const Eigen::Vector3d moved =
          ForwardKinematics(model.shape, theta).tip_in_camera[f] - at.tip_in_camera[f];
      EXPECT_GT(moved.dot(thumb_side), 0) << "finger " << f << " abducts towards the thumb";
      theta = rest;
      theta[FingerParam(f, 1)] = 0.5;
      const double towards_palm =  // the palm faces -z at rest
          at.tip_in_camera[f].z() - ForwardKinematics(model.shape, theta).tip_in_camera[f].z();
      EXPECT_GT(towards_palm, 0) << "finger " << f << " flexes towards the palm";
    }
  }
}

// The analytic gradient of every term on a left hand, against central differences (as
// objective_test.cc does for the right hand), with the data painted from the left model.
TEST(LeftHand, GradientOfEveryTermMatchesFiniteDifferences) {
  const HandModel model = MakeHandModel(1, 1, 1, 1, HandSide::kLeft);
  const CameraIntrinsics camera = Senz3dIntrinsics();
  HandPose truth = testing_scenes::OpenHandAt(-5, 60, 330);
  truth.segment<3>(3) = Eigen::Vector3d(0.3, -0.4, 0.2);
  const ImageMixture image = BuildImageMixture(
      FilterDepth(testing_scenes::PaintModel(model, truth, camera), {}), camera, {});
  ASSERT_GT(image.gaussians.size(), 20u);
  ObjectiveOptions options;
  HandPose previous2 = truth, previous = truth;
  previous2[0] -= 4, previous[0] -= 1, previous2[FingerParam(kIndex, 0)] = 0.1;
  ObjectiveContext ctx{
      &image,   &camera,  &model, &options, ModelSelfOverlap(model, options.collision_sigma_scale),
      previous, previous2};
  HandPose theta = truth;
  theta[1] += 3, theta[4] += 0.05;
  theta[FingerParam(kIndex, 0)] = 0.45;  // beyond its limit: E_lim active
  theta[FingerParam(kMiddle, 0)] = 0.05, theta[FingerParam(kRing, 0)] = -0.05;  // touching: E_col
  theta[FingerParam(kLittle, 1)] = 1.2;
  const ObjectiveTerms terms = EvaluateObjective(ctx, theta);
  EXPECT_GT(terms.of("col"), 0);
  EXPECT_GT(terms.of("lim"), 0);
  EXPECT_GT(terms.of("smo"), 0);
  testing_gradient::ExpectGradientMatches(ctx, theta);
  // And the reference objective agrees with the fast one on the left hand.
  EXPECT_NEAR(EvaluateObjectiveReference(ctx, theta).total, terms.total, 1e-9);
}

}  // namespace
}  // namespace handtrack
