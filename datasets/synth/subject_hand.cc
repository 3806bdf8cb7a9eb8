#include "datasets/synth/subject_hand.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "datasets/synth/tof_noise.h"

namespace handtrack::datasets {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Shape of the subject family, as fractions of the measurements (from the default
// subject, whose proportions were fitted to the Dexter 1 labels): MCP joints (distal as a
// fraction of the palm length, radial of the palm width), each digit's segments as
// fractions of its length, the capsule radii over the middle finger's proximal radius.
constexpr std::array<double, kDigits> kMcpDistal = {0, 0.90, 1.00, 0.886, 0.75};
constexpr std::array<double, kDigits> kMcpRadial = {0, 0.366, 0.085, -0.171, -0.439};
constexpr std::array<double, kDigits> kSplayDeg = {0, 6, 2, -8, -16};
constexpr std::array<std::array<double, kSegments>, kDigits> kSegmentFraction = {{
    {0.488, 0.317, 0.195},
    {0.515, 0.309, 0.176},
    {0.521, 0.310, 0.169},
    {0.493, 0.343, 0.164},
    {0.500, 0.310, 0.190},
}};
constexpr std::array<std::array<double, kSegments + 1>, kDigits> kRadiusFraction = {{
    {1.224, 0.969, 0.867, 0.765},
    {0.969, 0.847, 0.776, 0.714},
    {1.000, 0.867, 0.796, 0.735},
    {0.939, 0.816, 0.755, 0.704},
    {0.847, 0.735, 0.673, 0.633},
}};
constexpr double kThumbRollDeg = -55;  // turns the thumb's flexion across the palm

// The default subject (k = 0).
SubjectMeasurements DefaultMeasurements() {
  SubjectMeasurements m;
  m.hand_length_mm = 166;
  m.palm_length_mm = 88;
  m.palm_width_mm = 82;
  m.digit_length_ratio = {1.155, 0.958, 1.0, 0.944, 0.817};
  m.finger_thickness_mm = 19.6;
  m.thumb_cmc_in_wrist_mm = {16.5, 19, -3};
  m.thumb_rest_abduction_rad = 48 * kDeg;
  return m;
}

}  // namespace

nlohmann::json SubjectMeasurements::ToJson() const {
  return {{"hand_length_mm", hand_length_mm},
          {"palm_length_mm", palm_length_mm},
          {"palm_width_mm", palm_width_mm},
          {"digit_length_ratio", digit_length_ratio},
          {"finger_thickness_mm", finger_thickness_mm},
          {"thumb_cmc_in_wrist_mm",
           {thumb_cmc_in_wrist_mm.x(), thumb_cmc_in_wrist_mm.y(), thumb_cmc_in_wrist_mm.z()}},
          {"thumb_rest_abduction_deg", thumb_rest_abduction_rad / kDeg}};
}

SubjectMeasurements SubjectMeasurementsOf(int k) {
  SubjectMeasurements m = DefaultMeasurements();
  if (k == 0) return m;
  NoiseRng rng(0x5AB1EC7ull + 0x9E3779B97F4A7C15ull * static_cast<uint64_t>(k));
  // A normal draw clipped to +-2 standard deviations.
  auto draw = [&](double mean, double sd) {
    return mean + sd * std::clamp(rng.Gaussian(), -2.0, 2.0);
  };
  m.hand_length_mm = draw(178, 0.06 * 178);  // within +-12%
  const double scale = m.hand_length_mm / 178;
  m.palm_length_mm = m.hand_length_mm * draw(0.53, 0.015);
  m.palm_width_mm = m.hand_length_mm * draw(0.47, 0.025);
  m.digit_length_ratio = {draw(1.155, 0.04), draw(0.958, 0.025), 1.0, draw(0.944, 0.025),
                          draw(0.817, 0.03)};
  m.finger_thickness_mm = draw(19.6, 0.08 * 19.6) * scale;
  m.thumb_cmc_in_wrist_mm = Eigen::Vector3d(draw(16.5, 3), draw(19, 3), draw(-3, 2)) * scale;
  m.thumb_rest_abduction_rad = draw(48, 6) * kDeg;
  return m;
}

SubjectHand MakeSubject(const SubjectMeasurements& m) {
  SubjectHand s;
  s.measurements = m;
  const double r0 = m.finger_thickness_mm / 2;  // the middle finger's proximal radius
  const double middle_tip_radius = kRadiusFraction[2][3] * r0;
  const double middle_length = m.hand_length_mm - m.palm_length_mm - middle_tip_radius;
  for (int d = 0; d < kDigits; ++d) {
    SubjectHand::Digit& digit = s.digits[d];
    const double length = m.digit_length_ratio[d] * middle_length;
    for (int k = 0; k < kSegments; ++k) digit.length_mm[k] = kSegmentFraction[d][k] * length;
    for (int k = 0; k <= kSegments; ++k) digit.radius_mm[k] = kRadiusFraction[d][k] * r0;
    if (d == 0) {
      digit.base_in_wrist_mm = m.thumb_cmc_in_wrist_mm;
      digit.wrist_from_rest_base =
          Eigen::AngleAxisd(m.thumb_rest_abduction_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(kThumbRollDeg * kDeg, Eigen::Vector3d::UnitX());
    } else {
      digit.base_in_wrist_mm = {kMcpDistal[d] * m.palm_length_mm, kMcpRadial[d] * m.palm_width_mm,
                                0};
      digit.wrist_from_rest_base =
          Eigen::Quaterniond(Eigen::AngleAxisd(kSplayDeg[d] * kDeg, Eigen::Vector3d::UnitZ()));
    }
  }
  const double w = m.palm_width_mm / 82, l = m.palm_length_mm / 88;
  s.palm_box_centre_in_wrist_mm = {42 * l, -3 * w, 0};
  s.palm_box_half_extent_mm = {36 * l, 31 * w, 3};
  s.palm_box_rounding_mm = 10 * w;
  s.palm_landmark_in_wrist_mm = {45 * l, 4 * w, 0};
  s.forearm_near_in_wrist_mm = {-5, -2 * w, 1};
  s.forearm_far_in_wrist_mm = {-300, -4 * w, 4};
  s.forearm_near_radius_mm = 25 * w;
  s.forearm_far_radius_mm = 36 * w;
  return s;
}

PosedSubject PoseSubjectHand(const SubjectHand& subject, const SubjectPose& pose) {
  PosedSubject out;
  out.camera_from_wrist = Eigen::Isometry3d::Identity();
  out.camera_from_wrist.translate(pose.wrist_in_camera_mm);
  out.camera_from_wrist.rotate(pose.camera_from_wrist.normalized());
  for (int d = 0; d < kDigits; ++d) {
    const SubjectHand::Digit& digit = subject.digits[d];
    Eigen::Isometry3d frame = out.camera_from_wrist;
    frame.translate(digit.base_in_wrist_mm);
    frame.rotate(digit.wrist_from_rest_base);
    for (int k = 0; k < kSegments; ++k) {
      if (k > 0) frame.translate(Eigen::Vector3d(digit.length_mm[k - 1], 0, 0));
      frame.rotate(RotationFromVector(pose.joint_rotvec[d][k]));
      out.camera_from_segment[d][k] = frame;
    }
    out.landmark_in_camera[d] = frame * Eigen::Vector3d(digit.length_mm[kSegments - 1], 0, 0);
  }
  out.landmark_in_camera[kDigits] = out.camera_from_wrist * subject.palm_landmark_in_wrist_mm;
  return out;
}

}  // namespace handtrack::datasets
