// Test scenes for the tracker: depth images of the tracker's own model, so that the truth
// is known exactly.
#pragma once

#include <cmath>

#include "tracker/depth_image.h"
#include "tracker/hand_model.h"

namespace handtrack::testing_scenes {

// Each Gaussian of the model painted as its 1-sigma sphere (z-buffered).
inline DepthImage PaintModel(const HandModel& model, const HandPose& theta, const CameraIntrinsics& cam) {
  DepthImage depth(cam.width, cam.height);
  const std::vector<Eigen::Vector3d> c = GaussianCentres(model, ForwardKinematics(model.shape, theta));
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d dir = cam.Unproject(u, v, 1).normalized();
      for (size_t j = 0; j < c.size(); ++j) {
        const double r = model.gaussians[j].sigma_mm, b = dir.dot(c[j]);
        const double disc = b * b - (c[j].squaredNorm() - r * r);
        if (disc < 0) continue;
        const float z = static_cast<float>((b - std::sqrt(disc)) * dir.z());
        if (depth.at(u, v) == 0 || z < depth.at(u, v)) depth.at(u, v) = z;
      }
    }
  }
  return depth;
}

// An open hand, fingers slightly flexed, wrist at (x, y, z) mm.
inline HandPose OpenHandAt(double x, double y, double z) {
  HandPose theta = HandPose::Zero();
  theta.head<3>() = Eigen::Vector3d(x, y, z);
  for (int f = kIndex; f <= kLittle; ++f) theta[FingerParam(f, 1)] = 0.2, theta[FingerParam(f, 2)] = 0.3;
  theta[FingerParam(kThumb, 0)] = 0.2;
  return theta;
}

}  // namespace handtrack::testing_scenes
