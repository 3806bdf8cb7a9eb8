#include "tracker/hand_blob.h"

#include <Eigen/Eigenvalues>

namespace handtrack {

HandBlob FindHandBlob(const DepthImage& depth, const CameraIntrinsics& camera, double near_mm,
                      double far_mm) {
  HandBlob blob;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_sq = Eigen::Matrix3d::Zero();
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const double d = depth.at(u, v);
      if (!(d >= near_mm && d <= far_mm)) continue;
      const Eigen::Vector3d p = camera.Unproject(u, v, d);
      sum += p;
      sum_sq += p * p.transpose();
      ++blob.pixels;
    }
  }
  if (blob.pixels == 0) return blob;
  blob.centroid_in_camera = sum / blob.pixels;
  const Eigen::Matrix3d cov =
      sum_sq / blob.pixels - blob.centroid_in_camera * blob.centroid_in_camera.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // Eigen sorts eigenvalues in increasing order: reverse for "largest first".
  for (int i = 0; i < 3; ++i) {
    blob.principal_axes.col(i) = eig.eigenvectors().col(2 - i);
    blob.spread_mm[i] = std::sqrt(std::max(0.0, eig.eigenvalues()[2 - i]));
  }
  return blob;
}

}  // namespace handtrack
