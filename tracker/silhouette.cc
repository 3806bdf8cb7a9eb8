#include "tracker/silhouette.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handtrack {

// (The loops go through raw pointers: a uint8_t store may alias anything, so through a
// std::vector the compiler reloads its data pointer and size after every store.)

namespace {

// Calls fn(centre_u, centre_v, radius, box) for each of the model's projected 1-sigma
// disks, with its pixel box clipped to the image (maybe empty).
template <typename Fn>
void ForEachModelDisk(const HandModel& model, const HandPose& theta, const CameraIntrinsics& camera,
                      Fn fn) {
  const std::vector<Eigen::Vector3d> centres =
      GaussianCentres(model, ForwardKinematics(model.shape, theta));
  for (size_t j = 0; j < centres.size(); ++j) {
    const auto uv = camera.Project(centres[j]);
    if (!uv) continue;
    const double uc = uv->x(), vc = uv->y();
    const double r = model.gaussians[j].sigma_mm * camera.MeanFocal() / centres[j].z();
    const PixelBox box{std::max(0, static_cast<int>(std::floor(uc - r))),
                       std::max(0, static_cast<int>(std::floor(vc - r))),
                       std::min(camera.width - 1, static_cast<int>(std::ceil(uc + r))),
                       std::min(camera.height - 1, static_cast<int>(std::ceil(vc + r)))};
    fn(uc, vc, r, box);
  }
}

}  // namespace

std::vector<uint8_t> ModelSilhouette(const HandModel& model, const HandPose& theta,
                                     const CameraIntrinsics& camera) {
  std::vector<uint8_t> mask(static_cast<size_t>(camera.width) * camera.height, 0);
  uint8_t* const out = mask.data();
  ForEachModelDisk(model, theta, camera, [&](double uc, double vc, double r, const PixelBox& box) {
    for (int v = box.v0; v <= box.v1; ++v) {
      const double dv = v - vc;
      uint8_t* row = out + static_cast<size_t>(v) * camera.width;
      for (int u = box.u0; u <= box.u1; ++u) {
        const double du = u - uc;
        row[u] |= static_cast<uint8_t>(du * du + dv * dv <= r * r);
      }
    }
  });
  return mask;
}

PixelBox ModelSilhouetteBox(const HandModel& model, const HandPose& theta,
                            const CameraIntrinsics& camera) {
  PixelBox all;
  ForEachModelDisk(model, theta, camera,
                   [&](double, double, double, const PixelBox& box) { all = all.United(box); });
  return all;
}

std::vector<uint8_t> DataSilhouette(const DepthImage& filtered) {
  std::vector<uint8_t> mask(filtered.depth_mm.size());
  const float* depth = filtered.depth_mm.data();
  uint8_t* out = mask.data();
  for (size_t i = 0; i < mask.size(); ++i) out[i] = depth[i] > 0;
  return mask;
}

double SilhouetteIoU(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  const uint8_t* pa = a.data();
  const uint8_t* pb = b.data();
  const size_t n = std::min(a.size(), b.size());
  // Counted in 32-bit sums per block (they vectorise; 64-bit ones do not, well).
  constexpr size_t kBlock = size_t{1} << 24;
  size_t inter = 0, uni = 0;
  for (size_t start = 0; start < n; start += kBlock) {
    uint32_t block_inter = 0, block_uni = 0;
    for (size_t i = start; i < std::min(n, start + kBlock); ++i) {
      block_inter += pa[i] & pb[i];
      block_uni += pa[i] | pb[i];
    }
    inter += block_inter, uni += block_uni;
  }
  return uni > 0 ? static_cast<double>(inter) / uni : 0.0;
}

double SilhouetteIoUOutside(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                            const std::vector<uint8_t>& ignored) {
  const size_t n = std::min({a.size(), b.size(), ignored.size()});
  size_t inter = 0, uni = 0;
  for (size_t i = 0; i < n; ++i) {
    if (ignored[i]) continue;
    inter += a[i] && b[i];
    uni += a[i] || b[i];
  }
  return uni > 0 ? static_cast<double>(inter) / uni : 0.0;
}

double SilhouetteIoUNear(const std::vector<uint8_t>& model, const std::vector<uint8_t>& data,
                         const std::vector<uint8_t>& ignored, int width) {
  if (data.size() != model.size() || ignored.size() != model.size() || width <= 0)
    throw std::invalid_argument(
        fmt::format("SilhouetteIoUNear: masks of {}, {} and {} pixels, {} wide: not one image's",
                    model.size(), data.size(), ignored.size(), width));
  const int height = static_cast<int>(model.size() / width);
  const PixelBox box = MaskBox(model, width).Grown(0.5, width, height);
  uint32_t inter = 0, uni = 0;
  for (int v = box.v0; v <= box.v1; ++v) {
    const size_t row = static_cast<size_t>(v) * width;
    const uint8_t* m = model.data() + row;
    const uint8_t* d = data.data() + row;
    const uint8_t* o = ignored.data() + row;
    for (int u = box.u0; u <= box.u1; ++u) {
      const uint8_t keep = o[u] == 0;
      inter += m[u] & d[u] & keep, uni += (m[u] | d[u]) & keep;
    }
  }
  return uni > 0 ? static_cast<double>(inter) / uni : 0.0;
}

std::vector<uint8_t> HandSilhouette(const HandModel& model, const HandPose& theta,
                                    const CameraIntrinsics& camera) {
  return ModelSilhouette(HandOnly(model), theta, camera);
}

double HandMaskIoU(const HandModel& model, const HandPose& theta, const CameraIntrinsics& camera,
                   const std::vector<uint8_t>& hand_mask) {
  return SilhouetteIoU(HandSilhouette(model, theta, camera), hand_mask);
}

}  // namespace handtrack
