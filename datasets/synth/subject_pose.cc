#include "datasets/synth/subject_pose.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace handtrack::datasets {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}  // namespace

SubjectPose::SubjectPose() {
  for (auto& digit : joint_rotvec)
    for (Eigen::Vector3d& r : digit) r.setZero();
}

const std::array<SubjectDof, kNumSubjectDofs>& SubjectDofs() {
  static const std::array<SubjectDof, kNumSubjectDofs> kDofs = {{
      {0, 0, kFlexion, -20 * kDeg, 15 * kDeg, "thumb CMC flexion"},
      {0, 0, kAbduction, -10 * kDeg, 60 * kDeg, "thumb CMC abduction"},
      {0, 0, kTwist, 0 * kDeg, 45 * kDeg, "thumb CMC opposition"},
      {0, 1, kFlexion, 0 * kDeg, 50 * kDeg, "thumb MCP flexion"},
      {0, 2, kFlexion, -20 * kDeg, 80 * kDeg, "thumb IP flexion"},
      {1, 0, kFlexion, -45 * kDeg, 90 * kDeg, "index MCP flexion"},
      {1, 0, kAbduction, -25 * kDeg, 30 * kDeg, "index MCP abduction"},
      {1, 1, kFlexion, 0 * kDeg, 100 * kDeg, "index PIP flexion"},
      {1, 2, kFlexion, -10 * kDeg, 90 * kDeg, "index DIP flexion"},
      {2, 0, kFlexion, -45 * kDeg, 90 * kDeg, "middle MCP flexion"},
      {2, 0, kAbduction, -25 * kDeg, 25 * kDeg, "middle MCP abduction"},
      {2, 1, kFlexion, 0 * kDeg, 100 * kDeg, "middle PIP flexion"},
      {2, 2, kFlexion, -10 * kDeg, 90 * kDeg, "middle DIP flexion"},
      {3, 0, kFlexion, -45 * kDeg, 90 * kDeg, "ring MCP flexion"},
      {3, 0, kAbduction, -25 * kDeg, 25 * kDeg, "ring MCP abduction"},
      {3, 1, kFlexion, 0 * kDeg, 100 * kDeg, "ring PIP flexion"},
      {3, 2, kFlexion, -10 * kDeg, 90 * kDeg, "ring DIP flexion"},
      {4, 0, kFlexion, -45 * kDeg, 90 * kDeg, "little MCP flexion"},
      {4, 0, kAbduction, -30 * kDeg, 25 * kDeg, "little MCP abduction"},
      {4, 1, kFlexion, 0 * kDeg, 100 * kDeg, "little PIP flexion"},
      {4, 2, kFlexion, -10 * kDeg, 90 * kDeg, "little DIP flexion"},
  }};
  return kDofs;
}

double& DofValue(SubjectPose& pose, const SubjectDof& dof) {
  return pose.joint_rotvec[dof.digit][dof.segment][dof.axis];
}

double DofValue(const SubjectPose& pose, const SubjectDof& dof) {
  return pose.joint_rotvec[dof.digit][dof.segment][dof.axis];
}

Eigen::Matrix3d PalmTowardsCamera() {
  return (Eigen::Matrix3d() << 0, 1, 0, -1, 0, 0, 0, 0, 1).finished();
}

Eigen::Matrix3d RotationFromVector(const Eigen::Vector3d& rotvec) {
  const double angle = rotvec.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotvec / angle).toRotationMatrix();
}

SubjectPose Retract(const SubjectPose& pose, const SubjectTangent& delta) {
  SubjectPose out = pose;
  out.wrist_in_camera_mm += delta.head<3>();
  out.camera_from_wrist =
      Eigen::Quaterniond(RotationFromVector(delta.segment<3>(3))) * pose.camera_from_wrist;
  out.camera_from_wrist.normalize();
  const auto& dofs = SubjectDofs();
  for (int i = 0; i < kNumSubjectDofs; ++i) DofValue(out, dofs[i]) += delta[6 + i];
  return out;
}

SubjectPose ClampToSubjectLimits(SubjectPose pose) {
  for (const SubjectDof& dof : SubjectDofs()) {
    double& v = DofValue(pose, dof);
    v = std::clamp(v, dof.lo_rad, dof.hi_rad);
  }
  return pose;
}

}  // namespace handtrack::datasets
