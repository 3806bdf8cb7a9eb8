#include "tracker/hand_pose.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace handtrack {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::string_view PoseParamName(int index) {
  static constexpr std::array<std::string_view, kNumPoseParams> kNames = {
      "tx_mm",           "ty_mm",           "tz_mm",           "rotvec_x_rad",    "rotvec_y_rad",
      "rotvec_z_rad",    "thumb_cmc_abd",   "thumb_cmc_flex",  "thumb_mcp_flex",  "thumb_ip_flex",
      "index_mcp_abd",   "index_mcp_flex",  "index_pip_flex",  "index_dip_flex",  "middle_mcp_abd",
      "middle_mcp_flex", "middle_pip_flex", "middle_dip_flex", "ring_mcp_abd",    "ring_mcp_flex",
      "ring_pip_flex",   "ring_dip_flex",   "little_mcp_abd",  "little_mcp_flex", "little_pip_flex",
      "little_dip_flex"};
  return kNames.at(index);
}

const std::array<JointLimit, kNumPoseParams>& JointLimits() {
  static const std::array<JointLimit, kNumPoseParams> kLimits = [] {
    std::array<JointLimit, kNumPoseParams> l{};
    for (int i = 0; i < kNumGlobalParams; ++i) l[i] = {-kInf, kInf};
    // Thumb.
    l[FingerParam(kThumb, 0)] = {-15 * kDeg, 50 * kDeg};
    l[FingerParam(kThumb, 1)] = {-20 * kDeg, 45 * kDeg};
    l[FingerParam(kThumb, 2)] = {0 * kDeg, 60 * kDeg};
    l[FingerParam(kThumb, 3)] = {-10 * kDeg, 80 * kDeg};
    // Fingers: abduction is wider for index and little.
    const double abd[5] = {0, 20, 15, 15, 25};
    for (int f = kIndex; f <= kLittle; ++f) {
      l[FingerParam(f, 0)] = {-abd[f] * kDeg, abd[f] * kDeg};
      l[FingerParam(f, 1)] = {-20 * kDeg, 90 * kDeg};
      l[FingerParam(f, 2)] = {0 * kDeg, 110 * kDeg};
      l[FingerParam(f, 3)] = {0 * kDeg, 90 * kDeg};
    }
    return l;
  }();
  return kLimits;
}

Eigen::Matrix3d RotationExp(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

Eigen::Vector3d RotationLog(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d GlobalRotation(const HandPose& theta) { return RotationExp(theta.segment<3>(3)); }

void SetGlobalRotation(const Eigen::Matrix3d& camera_from_hand, HandPose& theta) {
  theta.segment<3>(3) = RotationLog(camera_from_hand);
}

HandPose Retract(const HandPose& theta, const HandPose& delta) {
  HandPose out = theta + delta;
  SetGlobalRotation(GlobalRotation(theta) * RotationExp(delta.segment<3>(3)), out);
  return out;
}

HandPose Difference(const HandPose& a, const HandPose& b) {
  HandPose d = a - b;
  d.segment<3>(3) = RotationLog(GlobalRotation(b).transpose() * GlobalRotation(a));
  return d;
}

HandPose Extrapolate(const HandPose& last, const HandPose& before, double alpha) {
  return Retract(last, alpha * Difference(last, before));
}

Eigen::Matrix3d InverseLeftJacobian(const Eigen::Vector3d& phi) {
  Eigen::Matrix3d k;  // [phi]x
  k << 0, -phi.z(), phi.y(), phi.z(), 0, -phi.x(), -phi.y(), phi.x(), 0;
  const double a = phi.norm();
  // (1 - (a/2) cot(a/2)) / a^2, by its series below 1e-4 rad.
  const double c = a < 1e-4 ? 1.0 / 12 + a * a / 720
                            : (1 - 0.5 * a * std::cos(0.5 * a) / std::sin(0.5 * a)) / (a * a);
  return Eigen::Matrix3d::Identity() - 0.5 * k + c * k * k;
}

}  // namespace handtrack
