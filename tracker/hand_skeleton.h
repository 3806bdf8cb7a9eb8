// Kinematic skeleton of a hand: a rigid palm (the root, at the wrist) and five chains of
// three bones: the tracker's, under its Gaussian model. (The synthetic
// benchmark's subjects have kinematics of their own: datasets/synth/subject_pose.h.)
//
// Bone b in 0..15: 0 = palm; 1 + 3f + k = bone k (0 proximal .. 2 distal) of finger f.
// Every bone's local frame has its origin at the bone's proximal joint and the bone
// running along local -y (so local -y of the distal bone points at the fingertip).
//
// A left hand is the mirror image of the right one in the hand frame's x: its finger bases,
// splay and thumb roll are mirrored, and its abduction joints turn the other way about
// their axes, so that the same theta means the same anatomical pose for both sides
// (positive abduction towards the thumb, positive flexion towards the palm) and the joint
// limits (hand_pose.h) are shared. Every point of a posed left hand, in the hand frame, is
// the right hand's with x negated.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "tracker/hand_pose.h"
#include "tracker/hand_side.h"

namespace handtrack {

inline constexpr int kNumBones = 1 + 3 * kNumFingers;
inline constexpr int kPalmBone = 0;
inline constexpr int FingerBone(int finger, int k) { return 1 + 3 * finger + k; }

struct FingerShape {
  Eigen::Vector3d base_in_hand;       // base joint (MCP; thumb: CMC) in the hand frame, mm
  double splay_rad = 0;               // rest rotation of the base frame about hand z
  double roll_rad = 0;                // then about the finger's own long axis (thumb only)
  std::array<double, 3> length_mm{};  // proximal, middle, distal (distal ends at the tip centre)
};

struct HandShape {
  HandSide side = HandSide::kRight;
  std::array<FingerShape, kNumFingers> fingers;  // of this side (mirrored for the left)

  // Same shape with lengths along the fingers scaled by `length`, widths across the hand
  // by `width` and the palm-normal direction by `depth` (the user-specific model scales),
  // and the digits' bones by `fingers` more (their proportion to the palm).
  HandShape Scaled(double length, double width, double depth, double fingers = 1) const;
};

// Proportions of an average adult hand (wrist to middle fingertip about 180 mm, palm
// width about 84 mm): the tracker's default model, as a right or a left hand.
HandShape DefaultHandShape(HandSide side = HandSide::kRight);

// +1 for a right hand, -1 for a left one: the sign of hand-frame x (and of the abduction
// axes) against the right hand's.
inline double MirrorSign(HandSide side) { return side == HandSide::kLeft ? -1.0 : 1.0; }

// A posed skeleton in the camera frame.
struct SkeletonPose {
  std::array<Eigen::Isometry3d, kNumBones> camera_from_bone;
  // For every rotational parameter i (3..25): its axis and a point on it, camera frame
  // (for 3..5, the tangent directions of the global rotation: the hand's axes).
  std::array<Eigen::Vector3d, kNumPoseParams> axis_in_camera;
  std::array<Eigen::Vector3d, kNumPoseParams> pivot_in_camera;

  // Fingertip centre of finger f (end of its distal bone), camera frame.
  std::array<Eigen::Vector3d, kNumFingers> tip_in_camera;
};

SkeletonPose ForwardKinematics(const HandShape& shape, const HandPose& theta);

// The parameters that move bone b: 0..5 for all bones, plus the finger's joints up to b.
// Returns their count; indices written to `params` (at most 10).
int ParamsMovingBone(int bone, std::array<int, 10>& params);

}  // namespace handtrack
