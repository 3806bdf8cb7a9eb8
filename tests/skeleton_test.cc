// The kinematic skeleton (hand_skeleton.h): its rest pose, its bones, and the point
// Jacobian the objective's gradient is built from (objective.cc: a point on bone b moves
// with parameter p by axis_p x (point - pivot_p), or along axis p for a translation, for
// the parameters ParamsMovingBone lists, and not at all with the others).
#include <gtest/gtest.h>

#include <random>

#include "tracker/hand_model.h"
#include "tracker/hand_skeleton.h"

namespace handtrack {
namespace {

// The point Jacobian column of parameter p for a point on `bone`, as objective.cc uses it.
Eigen::Vector3d AnalyticColumn(const SkeletonPose& pose, int bone, int p,
                               const Eigen::Vector3d& point) {
  std::array<int, 10> params;
  const int n = ParamsMovingBone(bone, params);
  if (std::find(params.begin(), params.begin() + n, p) == params.begin() + n)
    return Eigen::Vector3d::Zero();
  if (p < 3) return pose.axis_in_camera[p];
  return pose.axis_in_camera[p].cross(point - pose.pivot_in_camera[p]);
}

std::vector<HandPose> TestPoses() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> joint(-0.3, 1.2), turn(-1.5, 1.5);
  std::vector<HandPose> poses;
  for (int i = 0; i < 4; ++i) {
    HandPose theta;
    for (int p = 0; p < kNumPoseParams; ++p)
      theta[p] = p < 3 ? 0 : (p < 6 ? turn(rng) : joint(rng));
    theta.head<3>() = Eigen::Vector3d(10 * i, -20, 350);
    poses.push_back(theta);
  }
  // The old Euler singularity: a quarter turn about y.
  HandPose quarter = poses.front();
  SetGlobalRotation(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).matrix(),
                    quarter);
  poses.push_back(quarter);
  return poses;
}

TEST(Skeleton, PointJacobianMatchesFiniteDifferences) {
  for (const HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    const HandModel model = MakeHandModel(1.05, 0.95, 1.0, 1.0, side);
    for (const HandPose& theta : TestPoses()) {
      const SkeletonPose pose = ForwardKinematics(model.shape, theta);
      const std::vector<Eigen::Vector3d> centres = GaussianCentres(model, pose);
      for (int p = 0; p < kNumPoseParams; ++p) {
        const double h = p < 3 ? 1e-4 : 1e-6;
        const HandPose step = h * HandPose::Unit(p);
        const std::vector<Eigen::Vector3d> plus =
            GaussianCentres(model, ForwardKinematics(model.shape, Retract(theta, step)));
        const std::vector<Eigen::Vector3d> minus =
            GaussianCentres(model, ForwardKinematics(model.shape, Retract(theta, -step)));
        for (size_t j = 0; j < centres.size(); ++j) {
          const Eigen::Vector3d numeric = (plus[j] - minus[j]) / (2 * h);
          const Eigen::Vector3d analytic =
              AnalyticColumn(pose, model.gaussians[j].bone, p, centres[j]);
          ASSERT_LT((numeric - analytic).norm(), 1e-5 * std::max(1.0, numeric.norm()))
              << (side == HandSide::kLeft ? "left" : "right") << " hand, parameter " << p << " ("
              << PoseParamName(p) << "), Gaussian " << j << " on bone " << model.gaussians[j].bone;
        }
      }
    }
  }
}

TEST(Skeleton, ParamsMovingBoneAreTheGlobalOnesAndTheFingersJointsUpToIt) {
  std::array<int, 10> params;
  EXPECT_EQ(ParamsMovingBone(kPalmBone, params), kNumGlobalParams);
  for (int f = 0; f < kNumFingers; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int n = ParamsMovingBone(FingerBone(f, k), params);
      ASSERT_EQ(n, kNumGlobalParams + k + 2);
      for (int i = 0; i < kNumGlobalParams; ++i) EXPECT_EQ(params[i], i);
      for (int j = 0; j <= k + 1; ++j) EXPECT_EQ(params[kNumGlobalParams + j], FingerParam(f, j));
    }
  }
}

// At theta = 0 the hand frame is the camera's: fingers up the image (-y), the right hand's
// thumb towards +x and the left's towards -x; the middle finger is 180 mm from the wrist.
// In any pose each bone keeps its length.
TEST(Skeleton, RestPoseAndBoneLengths) {
  for (const HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    const HandShape shape = DefaultHandShape(side);
    const SkeletonPose rest = ForwardKinematics(shape, HandPose::Zero());
    EXPECT_NEAR(rest.tip_in_camera[kMiddle].y(), -180.0, 1e-9);
    EXPECT_NEAR(rest.tip_in_camera[kMiddle].z(), 0.0, 1e-9);
    for (int f = kIndex; f <= kLittle; ++f) EXPECT_LT(rest.tip_in_camera[f].y(), -140);
    EXPECT_GT(MirrorSign(side) * rest.tip_in_camera[kThumb].x(), 40);
    EXPECT_GT(MirrorSign(side) * rest.tip_in_camera[kIndex].x(),
              MirrorSign(side) * rest.tip_in_camera[kLittle].x());
    for (const HandPose& theta : TestPoses()) {
      const SkeletonPose pose = ForwardKinematics(shape, theta);
      for (int f = 0; f < kNumFingers; ++f) {
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d from = pose.camera_from_bone[FingerBone(f, k)].translation();
          const Eigen::Vector3d to = k < 2
                                         ? pose.camera_from_bone[FingerBone(f, k + 1)].translation()
                                         : pose.tip_in_camera[f];
          EXPECT_NEAR((to - from).norm(), shape.fingers[f].length_mm[k], 1e-9)
              << "finger " << f << " bone " << k;
        }
      }
    }
  }
}

}  // namespace
}  // namespace handtrack
