// The synthetic benchmark's subject: a solid hand surface that is NOT a sum of Gaussians.
//
// Each phalanx is a tapered capsule (the convex hull of two spheres), the palm a rounded
// box, the forearm a long tapered capsule rigidly attached to the palm that leaves the
// image. Proportions are those of a smaller hand than the tracker's default model
// (DefaultHandShape): wrist to middle fingertip about 160 mm instead of about 180 mm, palm
// 82 mm wide instead of about 84 mm, so that fitting a user-specific model matters.
//
// Ground-truth points, defined on the visible surface (the tracker's model uses the same
// definition on its own surface):
//  - fingertip f: the point of the fingertip sphere (centre = end of the distal bone,
//    radius tip_radius_mm(f)) nearest to the camera centre, c - r * c / |c|;
//  - palm centre: the palm's mid point (palm_centre_in_hand) moved towards the camera
//    centre by half the palm thickness.
#pragma once

#include <Eigen/Core>
#include <array>

#include "tracker/hand_skeleton.h"

namespace handtrack::datasets {

struct SubjectHand {
  HandShape skeleton;
  // Capsule radii of each finger at its base joint, second joint, third joint and tip.
  std::array<std::array<double, 4>, kNumFingers> radius_mm{};
  Eigen::Vector3d palm_box_centre_in_hand;
  Eigen::Vector3d palm_box_half_extent_mm;  // of the inner box; the rounding adds to it
  double palm_box_rounding_mm = 0;
  Eigen::Vector3d palm_centre_in_hand;
  Eigen::Vector3d forearm_near_in_hand, forearm_far_in_hand;
  double forearm_near_radius_mm = 0, forearm_far_radius_mm = 0;

  double tip_radius_mm(int finger) const { return radius_mm[finger][3]; }
  double palm_half_thickness_mm() const {
    return palm_box_half_extent_mm.z() + palm_box_rounding_mm;
  }
};

SubjectHand BenchmarkSubject();

// Ground-truth points (5 tips then palm centre) on the visible surface, camera frame.
std::array<Eigen::Vector3d, 6> SurfacePoints(const SubjectHand& subject, const SkeletonPose& pose);

}  // namespace handtrack::datasets
