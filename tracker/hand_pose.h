// The 26 pose parameters of the hand skeleton and their joint-limit table.
//
// Theta layout:
//   0..2   translation of the wrist (root) in the camera frame, mm
//   3..5   global rotation, Euler angles in rad: camera_from_hand = Rz(t5) * Ry(t4) * Rx(t3)
//   6 + 4f .. 9 + 4f  finger f (0 thumb, 1 index, 2 middle, 3 ring, 4 little), rad:
//          [abduction at the base, flexion at the base, flexion 2, flexion 3]
//          (thumb: CMC abduction, CMC flexion, MCP flexion, IP flexion;
//           fingers: MCP abduction, MCP flexion, PIP flexion, DIP flexion)
//
// Hand frame at Theta = 0 is aligned with the camera: fingers point along -y (up in the
// image), the thumb lies towards +x, the palm faces the camera (-z). It is a right hand.
// Positive flexion curls a finger towards the palm side; positive abduction turns it
// towards the thumb.
#pragma once

#include <Eigen/Core>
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

}  // namespace handtrack
