// Plain depth image and pinhole camera: the only image types the tracker sees.
//
// Conventions (used everywhere in the project):
//  - Camera frame is OpenCV's: x right, y down, z forward, millimetres.
//  - Pixel (u, v): u = column, v = row; the centre of pixel (0, 0) is at (0, 0).
//  - depth_mm is z-depth (not range). 0 means "no measurement"; readers map the sensors'
//    own invalid codes (e.g. Dexter 1's >= 32001) to 0 before the tracker sees a frame.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace handtrack {

struct CameraIntrinsics {
  int width = 320;
  int height = 240;
  double fx = 224.502;
  double fy = 230.494;
  double cx = 160.0;
  double cy = 120.0;

  // Empty when valid, else a message naming the bad value.
  std::optional<std::string> Check() const;

  // Focal length for isotropic quantities (projected Gaussian sigma): sqrt(fx * fy).
  double MeanFocal() const;

  // Pixel of a camera-frame point; nullopt when z <= 0.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& point_in_camera) const;

  // Camera-frame point at pixel (u, v) with z-depth depth_mm.
  Eigen::Vector3d Unproject(double u, double v, double depth_mm) const;
};

// The Senz3D (Creative Gesture Camera) intrinsics used with Dexter 1.
CameraIntrinsics Senz3dIntrinsics();

struct DepthImage {
  int width = 0;
  int height = 0;
  std::vector<float> depth_mm;  // row-major, width * height, 0 = invalid

  DepthImage() = default;
  DepthImage(int w, int h) : width(w), height(h), depth_mm(static_cast<size_t>(w) * h, 0.f) {}

  float at(int u, int v) const { return depth_mm[static_cast<size_t>(v) * width + u]; }
  float& at(int u, int v) { return depth_mm[static_cast<size_t>(v) * width + u]; }
  bool empty() const { return depth_mm.empty(); }
};

}  // namespace handtrack
