// The hand blob of a depth frame: the valid pixels inside the tracking range, as a 3D
// point cloud summarised by its centroid and principal axes. Used to place the first
// frame's rest pose (and by the do-nothing baseline).
#pragma once

#include <Eigen/Core>

#include "tracker/depth_image.h"

namespace handtrack {

struct HandBlob {
  int pixels = 0;  // valid pixels in range; 0 = no hand found
  Eigen::Vector3d centroid_in_camera = Eigen::Vector3d::Zero();
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();  // columns, largest spread first
  Eigen::Vector3d spread_mm = Eigen::Vector3d::Zero();           // standard deviation per axis
};

HandBlob FindHandBlob(const DepthImage& depth, const CameraIntrinsics& camera, double near_mm,
                      double far_mm);

}  // namespace handtrack
