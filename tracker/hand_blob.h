// The hand blob of a depth frame: the valid pixels inside the tracking range, as a 3D
// point cloud summarised by its centroid and principal axes. Used to place the first
// frame's rest pose (and by the do-nothing baseline).
#pragma once

#include <Eigen/Core>
#include <array>

#include "tracker/depth_image.h"

namespace handtrack {

struct HandBlob {
  int pixels = 0;  // valid pixels in range; 0 = no hand found
  Eigen::Vector3d centroid_in_camera = Eigen::Vector3d::Zero();
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  // columns, largest spread first
  Eigen::Vector3d spread_mm = Eigen::Vector3d::Zero();           // standard deviation per axis
  // The blob's two ends along the first principal axis (2nd and 98th percentile of the
  // points' positions along it), camera frame.
  std::array<Eigen::Vector3d, 2> axis_ends_in_camera{};
};

HandBlob FindHandBlob(const DepthImage& depth, const CameraIntrinsics& camera, double near_mm,
                      double far_mm);

}  // namespace handtrack
