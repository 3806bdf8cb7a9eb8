// The 26 pose parameters of the hand skeleton and their joint-limit table.
//
// Theta layout:
//   0..2   translation of the wrist (root) in the camera frame, mm
//   3..5   global rotation camera_from_hand as a rotation vector (axis times angle, rad,
//          camera frame): R = exp([t3 t4 t5]). The optimiser never adds to it: it turns
//          the hand about its own axes, R <- R exp(delta) (Retract), so there is no gimbal
//          lock (the ZYX Euler angles used before were singular at a 90 degree turn about
//          y). On synthdev the hand's axes beat the camera's as step directions: 13.25
//          against 14.49 mm (Euler 14.69), no recovery 15.67 against 15.03 (Euler 17.97).
//   6 + 4f .. 9 + 4f  finger f (0 thumb, 1 index, 2 middle, 3 ring, 4 little), rad:
//          [abduction at the base, flexion at the base, flexion 2, flexion 3]
//          (thumb: CMC abduction, CMC flexion, MCP flexion, IP flexion;
//           fingers: MCP abduction, MCP flexion, PIP flexion, DIP flexion)
//
// Hand frame at Theta = 0 is aligned with the camera: fingers point along -y (up in the
// image), the thumb lies towards +x, the palm faces the camera (-z) for a right hand; a
// left hand is its mirror image (thumb towards -x; hand_skeleton.h). On both, positive
// flexion curls a finger towards the palm side and positive abduction turns it towards the
// thumb.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string_view>

namespace handtrack {

inline constexpr int kNumPoseParams = 26;
inline constexpr int kNumFingers = 5;  // thumb first
inline constexpr int kNumGlobalParams = 6;
using HandPose = Eigen::Matrix<double, kNumPoseParams, 1>;

enum Finger : int { kThumb = 0, kIndex = 1, kMiddle = 2, kRing = 3, kLittle = 4 };

inline constexpr int FingerParam(int finger, int joint) {
  return kNumGlobalParams + 4 * finger + joint;
}

std::string_view PoseParamName(int index);

struct JointLimit {
  double lo_rad;
  double hi_rad;
};

// Anatomical range of motion of the 20 finger joints (rad), indexed like Theta.
// Global parameters have no limits (lo = -inf, hi = +inf).
// Sources: typical active ranges of motion (e.g. Hume et al. 1990; Lee & Kunii 1995):
// MCP flexion -20..90 deg, PIP 0..110, DIP 0..90, MCP abduction about +-20 deg;
// thumb CMC abduction -15..50, CMC flexion -20..45, MCP 0..60, IP -10..80.
const std::array<JointLimit, kNumPoseParams>& JointLimits();

// The pose space is R^3 x SO(3) x R^20. A step or difference `delta` has the layout of
// theta, with delta[3..5] a rotation vector in the hand frame (a right perturbation);
// gradients of the objective are with respect to such deltas at 0.
Eigen::Matrix3d GlobalRotation(const HandPose& theta);  // camera_from_hand
void SetGlobalRotation(const Eigen::Matrix3d& camera_from_hand, HandPose& theta);
// theta moved by delta: translation and joints added, R <- R exp(delta_rot).
HandPose Retract(const HandPose& theta, const HandPose& delta);
// The delta that takes b to a: Retract(b, Difference(a, b)) == a.
HandPose Difference(const HandPose& a, const HandPose& b);
// The constant-velocity prediction last + alpha (last - before), on the manifold.
HandPose Extrapolate(const HandPose& last, const HandPose& before, double alpha);

// d log(exp(delta) A) / d delta at delta = 0, with phi = log(A): the inverse of SO(3)'s
// left Jacobian at phi (|phi| < pi). Its transpose is d log(A exp(delta)) / d delta.
Eigen::Matrix3d InverseLeftJacobian(const Eigen::Vector3d& phi);
Eigen::Vector3d RotationLog(const Eigen::Matrix3d& r);
Eigen::Matrix3d RotationExp(const Eigen::Vector3d& phi);

}  // namespace handtrack
