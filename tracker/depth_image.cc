#include "tracker/depth_image.h"

#include <fmt/format.h>

#include <cmath>

namespace handtrack {

std::optional<std::string> CameraIntrinsics::Check() const {
  if (width <= 0 || height <= 0)
    return fmt::format("image size {}x{} is not positive", width, height);
  if (!(std::isfinite(fx) && fx > 0)) return fmt::format("fx = {} is not a positive number", fx);
  if (!(std::isfinite(fy) && fy > 0)) return fmt::format("fy = {} is not a positive number", fy);
  if (!std::isfinite(cx) || !std::isfinite(cy))
    return fmt::format("principal point ({}, {}) is not finite", cx, cy);
  return std::nullopt;
}

double CameraIntrinsics::MeanFocal() const { return std::sqrt(fx * fy); }

std::optional<Eigen::Vector2d> CameraIntrinsics::Project(const Eigen::Vector3d& p) const {
  if (!(p.z() > 0)) return std::nullopt;
  return Eigen::Vector2d(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
}

Eigen::Vector3d CameraIntrinsics::Unproject(double u, double v, double depth_mm) const {
  return {(u - cx) / fx * depth_mm, (v - cy) / fy * depth_mm, depth_mm};
}

CameraIntrinsics Senz3dIntrinsics() { return CameraIntrinsics{}; }

}  // namespace handtrack
