#include "tracker/hand_blob.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <vector>

namespace handtrack {

HandBlob FindHandBlob(const DepthImage& depth, const CameraIntrinsics& camera, double near_mm,
                      double far_mm) {
  HandBlob blob;
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_sq = Eigen::Matrix3d::Zero();
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const double d = depth.at(u, v);
      if (!(d >= near_mm && d <= far_mm)) continue;
      const Eigen::Vector3d p = camera.Unproject(u, v, d);
      points.push_back(p);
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
  std::vector<double> along;
  along.reserve(points.size());
  for (const Eigen::Vector3d& p : points)
    along.push_back((p - blob.centroid_in_camera).dot(blob.principal_axes.col(0)));
  std::sort(along.begin(), along.end());
  const auto at = [&](double q) { return along[static_cast<size_t>(q * (along.size() - 1))]; };
  blob.axis_ends_in_camera[0] = blob.centroid_in_camera + at(0.02) * blob.principal_axes.col(0);
  blob.axis_ends_in_camera[1] = blob.centroid_in_camera + at(0.98) * blob.principal_axes.col(0);
  return blob;
}

}  // namespace handtrack
