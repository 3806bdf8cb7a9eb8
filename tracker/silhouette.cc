#include "tracker/silhouette.h"

#include <algorithm>
#include <cmath>

namespace handtrack {

std::vector<uint8_t> ModelSilhouette(const HandModel& model, const HandPose& theta,
                                     const CameraIntrinsics& camera) {
  std::vector<uint8_t> mask(static_cast<size_t>(camera.width) * camera.height, 0);
  const std::vector<Eigen::Vector3d> centres =
      GaussianCentres(model, ForwardKinematics(model.shape, theta));
  for (size_t j = 0; j < centres.size(); ++j) {
    const auto uv = camera.Project(centres[j]);
    if (!uv) continue;
    const double r = model.gaussians[j].sigma_mm * camera.MeanFocal() / centres[j].z();
    const int v0 = std::max(0, static_cast<int>(std::floor(uv->y() - r)));
    const int v1 = std::min(camera.height - 1, static_cast<int>(std::ceil(uv->y() + r)));
    const int u0 = std::max(0, static_cast<int>(std::floor(uv->x() - r)));
    const int u1 = std::min(camera.width - 1, static_cast<int>(std::ceil(uv->x() + r)));
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        const double du = u - uv->x(), dv = v - uv->y();
        if (du * du + dv * dv <= r * r) mask[static_cast<size_t>(v) * camera.width + u] = 1;
      }
    }
  }
  return mask;
}

std::vector<uint8_t> DataSilhouette(const DepthImage& filtered) {
  std::vector<uint8_t> mask(filtered.depth_mm.size(), 0);
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = filtered.depth_mm[i] > 0;
  return mask;
}

double SilhouetteIoU(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  size_t inter = 0, uni = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    inter += a[i] & b[i];
    uni += a[i] | b[i];
  }
  return uni > 0 ? static_cast<double>(inter) / uni : 0.0;
}

}  // namespace handtrack
