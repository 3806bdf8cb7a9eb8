#include "tracker/hand_pose.h"

#include <limits>
#include <numbers>

namespace handtrack {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::string_view PoseParamName(int index) {
  static constexpr std::array<std::string_view, kNumPoseParams> kNames = {
      "tx_mm",           "ty_mm",           "tz_mm",           "rx_rad",          "ry_rad",
      "rz_rad",          "thumb_cmc_abd",   "thumb_cmc_flex",  "thumb_mcp_flex",  "thumb_ip_flex",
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

}  // namespace handtrack
