// Ray casting of the subject's surface (tapered capsules, a rounded box, a wall).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "datasets/synth/subject_hand.h"
#include "tracker/depth_image.h"

namespace handtrack::datasets {

// Convex hull of two spheres (a, ra) and (b, rb).
struct TaperedCapsule {
  Eigen::Vector3d a, b;
  double ra, rb;
  double SignedDistance(const Eigen::Vector3d& p) const;  // exact
};

// Box with half extents `half_extent` grown by `rounding`, in its own frame.
struct RoundedBox {
  Eigen::Isometry3d camera_from_box;
  Eigen::Vector3d half_extent;
  double rounding;
  double SignedDistance(const Eigen::Vector3d& p_in_camera) const;  // exact
};

// The posed subject in the camera frame, plus a background plane n.x = offset.
struct SurfaceScene {
  std::vector<TaperedCapsule> capsules;
  std::vector<RoundedBox> boxes;
  Eigen::Vector3d wall_normal{0, 0, 1};
  double wall_offset_mm = 850;
};

// The subject's surface in a pose (PoseSubjectHand), in front of a wall; without the forearm
// when with_forearm is false (the hand's own silhouette, synth_writer.h).
SurfaceScene SubjectScene(const SubjectHand& subject, const PosedSubject& posed,
                          const Eigen::Vector3d& wall_normal, double wall_offset_mm,
                          bool with_forearm = true);

// Distance along the unit ray from the camera centre to the first surface hit; a
// negative value when nothing is hit within max_range_mm.
inline constexpr double kMaxRangeMm = 3000;  // RenderDepth's range
double CastRay(const SurfaceScene& scene, const Eigen::Vector3d& ray_direction,
               double max_range_mm = kMaxRangeMm);

// Noise-free z-depth image (mm, 0 = no hit), one ray through each pixel centre.
DepthImage RenderDepth(const SurfaceScene& scene, const CameraIntrinsics& camera);

// The same of the capsules and boxes alone (the wall left out), casting rays only through
// the pixels that the primitives' bounding spheres can cover: the image of one hand for its
// silhouette (hands_overlap.h) in a fraction of RenderDepth's time.
DepthImage RenderPrimitives(const SurfaceScene& scene, const CameraIntrinsics& camera);

}  // namespace handtrack::datasets
