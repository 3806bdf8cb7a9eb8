#include "datasets/synth/ground_truth_points.h"

#include "datasets/synth/surface_renderer.h"

namespace handtrack::datasets {
namespace {

// The first hit of the ray through `landmark` on a scene holding one part; the point one
// `depth_mm` nearer the camera when the ray misses it (it cannot: the landmark is inside).
Eigen::Vector3d FirstHit(SurfaceScene part, const Eigen::Vector3d& landmark, double depth_mm) {
  part.wall_normal = Eigen::Vector3d::UnitZ();
  part.wall_offset_mm = 1e9;  // no wall
  const Eigen::Vector3d dir = landmark.normalized();
  const double t = CastRay(part, dir, landmark.norm() + 1);
  return t > 0 ? Eigen::Vector3d(t * dir) : Eigen::Vector3d(landmark - depth_mm * dir);
}

}  // namespace

std::array<double, kDigits + 1> LandmarkDepthsMm(const SubjectHand& subject) {
  std::array<double, kDigits + 1> depth;
  for (int d = 0; d < kDigits; ++d) depth[d] = subject.digits[d].radius_mm[kSegments];
  depth[kDigits] = subject.palm_box_half_extent_mm.z() + subject.palm_box_rounding_mm;
  return depth;
}

std::array<Eigen::Vector3d, kDigits + 1> GroundTruthPoints(const SubjectHand& subject,
                                                           const PosedSubject& posed) {
  const std::array<double, kDigits + 1> depth = LandmarkDepthsMm(subject);
  std::array<Eigen::Vector3d, kDigits + 1> out;
  for (int d = 0; d < kDigits; ++d) {
    const SubjectHand::Digit& digit = subject.digits[d];
    const Eigen::Isometry3d& distal = posed.camera_from_segment[d][kSegments - 1];
    SurfaceScene part;
    part.capsules.push_back({distal.translation(), posed.landmark_in_camera[d],
                             digit.radius_mm[kSegments - 1], digit.radius_mm[kSegments]});
    out[d] = FirstHit(part, posed.landmark_in_camera[d], depth[d]);
  }
  SurfaceScene palm;
  Eigen::Isometry3d camera_from_box = posed.camera_from_wrist;
  camera_from_box.translate(subject.palm_box_centre_in_wrist_mm);
  palm.boxes.push_back(
      {camera_from_box, subject.palm_box_half_extent_mm, subject.palm_box_rounding_mm});
  out[kDigits] = FirstHit(palm, posed.landmark_in_camera[kDigits], depth[kDigits]);
  return out;
}

}  // namespace handtrack::datasets
