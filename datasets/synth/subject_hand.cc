#include "datasets/synth/subject_hand.h"

#include <numbers>

namespace handtrack::datasets {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Vector3d TowardsCamera(const Eigen::Vector3d& p, double distance_mm) {
  return p - distance_mm * p.normalized();
}
}  // namespace

SubjectHand BenchmarkSubject() {
  SubjectHand s;
  // Proportions fitted once to the Dexter 1 labels (coordinate descent on the mean IK
  // residual over every 4th frame of all seven sequences), so that the subject can make
  // the actor's poses; rounded to 0.1 mm / 0.1 deg.
  HandShape& k = s.skeleton;
  k.fingers[kThumb] = {{19, -16.5, -3}, 48.4 * kDeg, 55 * kDeg, {40, 26, 16}};
  k.fingers[kIndex] = {{30, -79, 0}, 5.3 * kDeg, 0, {35, 21, 12}};
  k.fingers[kMiddle] = {{7, -88, 0}, 2.3 * kDeg, 0, {37, 22, 12}};
  k.fingers[kRing] = {{-14, -78, 0}, -8.6 * kDeg, 0, {33, 23, 11}};
  k.fingers[kLittle] = {{-36, -66, 0}, -16.9 * kDeg, 0, {29, 18, 11}};

  s.radius_mm[kThumb] = {12.0, 9.5, 8.5, 7.5};
  s.radius_mm[kIndex] = {9.5, 8.3, 7.6, 7.0};
  s.radius_mm[kMiddle] = {9.8, 8.5, 7.8, 7.2};
  s.radius_mm[kRing] = {9.2, 8.0, 7.4, 6.9};
  s.radius_mm[kLittle] = {8.3, 7.2, 6.6, 6.2};

  s.palm_box_centre_in_hand = {-3, -42, 0};
  s.palm_box_half_extent_mm = {31, 36, 3};
  s.palm_box_rounding_mm = 10;
  s.palm_centre_in_hand = {4, -45, 0};

  s.forearm_near_in_hand = {-2, 5, 1};
  s.forearm_far_in_hand = {-4, 300, 4};
  s.forearm_near_radius_mm = 25;
  s.forearm_far_radius_mm = 36;
  return s;
}

std::array<Eigen::Vector3d, 6> SurfacePoints(const SubjectHand& subject, const SkeletonPose& pose) {
  std::array<Eigen::Vector3d, 6> out;
  for (int f = 0; f < kNumFingers; ++f) {
    out[f] = TowardsCamera(pose.tip_in_camera[f], subject.tip_radius_mm(f));
  }
  const Eigen::Vector3d palm = pose.camera_from_bone[kPalmBone] * subject.palm_centre_in_hand;
  out[5] = TowardsCamera(palm, subject.palm_half_thickness_mm());
  return out;
}

}  // namespace handtrack::datasets
