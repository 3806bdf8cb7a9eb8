#include "tracker/hand_blob.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstddef>
#include <vector>

namespace handtrack {

HandBlob FindHandBlob(const DepthImage& depth, const CameraIntrinsics& camera, double near_mm,
                      double far_mm) {
  HandBlob blob;
  // (& rather than &&: no branch.)
  auto in_range = [&](double d) {
    return static_cast<int>(d >= near_mm) & static_cast<int>(d <= far_mm);
  };
  const int w = depth.width;
  // A pixel (u, v) at depth d is the point (x_per_mm[u] d, y_per_mm[v] d, d).
  std::vector<double> x_per_mm(w), y_per_mm(depth.height);
  for (int u = 0; u < w; ++u) x_per_mm[u] = (u - camera.cx) / camera.fx;
  for (int v = 0; v < depth.height; ++v) y_per_mm[v] = (v - camera.cy) / camera.fy;
  // The pixels in range, listed (without a branch per pixel: whether a pixel is valid is
  // hard to predict at the hand's noisy rim) within the box of rows and columns that hold
  // any, found by passes that vectorise.
  std::vector<int> column_any(w, 0);
  int v0 = depth.height, v1 = -1;
  for (int v = 0; v < depth.height; ++v) {
    const float* row = &depth.depth_mm[static_cast<size_t>(v) * w];
    int row_any = 0;
    for (int u = 0; u < w; ++u) {
      const int in = in_range(row[u]);
      column_any[u] |= in, row_any |= in;
    }
    if (row_any) v0 = std::min(v0, v), v1 = v;
  }
  const auto first = std::find(column_any.begin(), column_any.end(), 1);
  const int u0 = static_cast<int>(first - column_any.begin());
  const int u1 = w - 1 - static_cast<int>(std::find(column_any.rbegin(), column_any.rend(), 1) -
                                          column_any.rbegin());
  std::vector<int> valid(v1 >= v0 ? static_cast<size_t>(v1 - v0 + 1) * (u1 - u0 + 1) : 0);
  int n = 0;
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      const int i = v * w + u;
      valid[n] = i;
      n += in_range(depth.depth_mm[i]);
    }
  }
  valid.resize(n);
  auto point = [&](int i) {
    const double d = depth.depth_mm[i];
    return Eigen::Vector3d(x_per_mm[i % w] * d, y_per_mm[i / w] * d, d);
  };
  // The moments in scalars: an Eigen 3x3 accumulator stalls on its stack temporaries.
  double sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  for (const int i : valid) {
    const Eigen::Vector3d p = point(i);
    const double x = p.x(), y = p.y(), d = p.z();
    sx += x, sy += y, sz += d;
    sxx += x * x, sxy += x * y, sxz += x * d, syy += y * y, syz += y * d, szz += d * d;
  }
  blob.pixels = n;
  if (blob.pixels == 0) return blob;
  const Eigen::Vector3d sum(sx, sy, sz);
  Eigen::Matrix3d sum_sq;
  sum_sq << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
  blob.centroid_in_camera = sum / blob.pixels;
  const Eigen::Matrix3d cov =
      sum_sq / blob.pixels - blob.centroid_in_camera * blob.centroid_in_camera.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // Eigen sorts eigenvalues in increasing order: reverse for "largest first".
  for (int i = 0; i < 3; ++i) {
    blob.principal_axes.col(i) = eig.eigenvectors().col(2 - i);
    blob.spread_mm[i] = std::sqrt(std::max(0.0, eig.eigenvalues()[2 - i]));
  }
  std::vector<double> along(n);
  for (int k = 0; k < n; ++k)
    along[k] = (point(valid[k]) - blob.centroid_in_camera).dot(blob.principal_axes.col(0));
  // The 2% and 98% quantiles: the elements a full sort would put at q (n - 1). The second
  // search needs only the part before the first's element (all of it is <= that).
  const auto k_lo = along.begin() + static_cast<std::ptrdiff_t>(0.02 * (n - 1));
  const auto k_hi = along.begin() + static_cast<std::ptrdiff_t>(0.98 * (n - 1));
  std::nth_element(along.begin(), k_hi, along.end());
  std::nth_element(along.begin(), k_lo, k_hi);
  blob.axis_ends_in_camera[0] = blob.centroid_in_camera + *k_lo * blob.principal_axes.col(0);
  blob.axis_ends_in_camera[1] = blob.centroid_in_camera + *k_hi * blob.principal_axes.col(0);
  return blob;
}

}  // namespace handtrack
