#include "tracker/hand_skeleton.h"

#include <cmath>
#include <numbers>

namespace handtrack {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Matrix3d RotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d RotY(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d RotZ(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

HandShape HandShape::Scaled(double length, double width, double depth, double fingers) const {
  HandShape s = *this;
  for (FingerShape& f : s.fingers) {
    f.base_in_hand = Eigen::Vector3d(f.base_in_hand.x() * width, f.base_in_hand.y() * length,
                                     f.base_in_hand.z() * depth);
    for (double& l : f.length_mm) l *= length * fingers;
  }
  return s;
}

HandShape DefaultHandShape(HandSide side) {
  HandShape s;
  s.side = side;
  // Hand frame: origin at the wrist centre, fingers along -y, thumb towards +x,
  // palm surface towards -z. Middle finger 90 mm from wrist to MCP, 90 mm MCP to tip.
  s.fingers[kThumb] = {{20, -22, -8}, 42 * kDeg, 50 * kDeg, {44, 32, 24}};
  s.fingers[kIndex] = {{26, -86, 0}, 4 * kDeg, 0, {43, 25, 16}};
  s.fingers[kMiddle] = {{7, -90, 0}, 0, 0, {46, 28, 16}};
  s.fingers[kRing] = {{-11, -86, 0}, -4 * kDeg, 0, {43, 27, 16}};
  s.fingers[kLittle] = {{-28, -78, 0}, -9 * kDeg, 0, {35, 20, 15}};
  // The left hand: x mirrored; a rotation about z or y (splay, roll) turns the other way.
  const double mirror = MirrorSign(side);
  for (FingerShape& f : s.fingers) {
    f.base_in_hand.x() *= mirror;
    f.splay_rad *= mirror;
    f.roll_rad *= mirror;
  }
  return s;
}

SkeletonPose ForwardKinematics(const HandShape& shape, const HandPose& theta) {
  SkeletonPose out;
  const Eigen::Vector3d wrist(theta[0], theta[1], theta[2]);
  const Eigen::Matrix3d rot = GlobalRotation(theta);
  // Translations: the direction of motion. Global rotation: the hand's axes through the
  // wrist, the directions of a tangent step R <- R exp(delta) (hand_pose.h).
  for (int i = 0; i < 3; ++i) {
    out.axis_in_camera[i] = Eigen::Vector3d::Unit(i);
    out.axis_in_camera[3 + i] = rot.col(i);
    out.pivot_in_camera[i] = out.pivot_in_camera[3 + i] = wrist;
  }

  Eigen::Isometry3d palm = Eigen::Isometry3d::Identity();
  palm.linear() = rot;
  palm.translation() = wrist;
  out.camera_from_bone[kPalmBone] = palm;

  const double mirror = MirrorSign(shape.side);  // abduction turns about -z on a left hand
  for (int f = 0; f < kNumFingers; ++f) {
    const FingerShape& fs = shape.fingers[f];
    // Base frame: at the base joint, rest rotation (splay, then roll about the bone).
    Eigen::Isometry3d base = palm;
    base.translate(fs.base_in_hand);
    base.rotate(RotZ(fs.splay_rad) * RotY(fs.roll_rad));
    const int p0 = FingerParam(f, 0);
    out.axis_in_camera[p0] = mirror * base.linear().col(2);
    out.pivot_in_camera[p0] = base.translation();
    base.rotate(RotZ(mirror * theta[p0]));

    Eigen::Isometry3d bone = base;
    for (int k = 0; k < 3; ++k) {
      const int p = FingerParam(f, k + 1);
      out.axis_in_camera[p] = bone.linear().col(0);
      out.pivot_in_camera[p] = bone.translation();
      bone.rotate(RotX(theta[p]));
      out.camera_from_bone[FingerBone(f, k)] = bone;
      bone.translate(Eigen::Vector3d(0, -fs.length_mm[k], 0));
    }
    out.tip_in_camera[f] = bone.translation();
  }
  return out;
}

int ParamsMovingBone(int bone, std::array<int, 10>& params) {
  int n = 0;
  for (int i = 0; i < kNumGlobalParams; ++i) params[n++] = i;
  if (bone == kPalmBone) return n;
  const int f = (bone - 1) / 3;
  const int k = (bone - 1) % 3;
  for (int j = 0; j <= k + 1; ++j) params[n++] = FingerParam(f, j);
  return n;
}

}  // namespace handtrack
