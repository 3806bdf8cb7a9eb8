#include "tracker/silhouette.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace handtrack {

// (The loops go through raw pointers: a uint8_t store may alias anything, so through a
// std::vector the compiler reloads its data pointer and size after every store.)

namespace {

// The model's projected 1-sigma disks: centre, radius and pixel box clipped to the image
// (maybe empty).
struct Disk {
  double uc, vc, r;
  PixelBox box;
};
std::vector<Disk> Disks(const HandModel& model, const HandPose& theta,
                        const CameraIntrinsics& camera) {
  const std::vector<Eigen::Vector3d> centres =
      GaussianCentres(model, ForwardKinematics(model.shape, theta));
  std::vector<Disk> disks;
  disks.reserve(centres.size());
  for (size_t j = 0; j < centres.size(); ++j) {
    const auto uv = camera.Project(centres[j]);
    if (!uv) continue;
    const double uc = uv->x(), vc = uv->y();
    const double r = model.gaussians[j].sigma_mm * camera.MeanFocal() / centres[j].z();
    const PixelBox box{std::max(0, static_cast<int>(std::floor(uc - r))),
                       std::max(0, static_cast<int>(std::floor(vc - r))),
                       std::min(camera.width - 1, static_cast<int>(std::ceil(uc + r))),
                       std::min(camera.height - 1, static_cast<int>(std::ceil(vc + r)))};
    disks.push_back({uc, vc, r, box});
  }
  return disks;
}

// The box of the disks' boxes (empty when there are none, or all are).
PixelBox BoxOf(const std::vector<Disk>& disks) {
  PixelBox all;
  for (const Disk& d : disks) all = all.United(d.box);
  return all;
}

// The disks' pixels set in `out`, a mask of `box` (row-major, its width a row).
void DrawDisks(const std::vector<Disk>& disks, const PixelBox& box, uint8_t* out) {
  const int width = box.u1 - box.u0 + 1;
  for (const Disk& d : disks) {
    for (int v = d.box.v0; v <= d.box.v1; ++v) {
      const double dv = v - d.vc;
      uint8_t* row = out + static_cast<size_t>(v - box.v0) * width - box.u0;
      for (int u = d.box.u0; u <= d.box.u1; ++u) {
        const double du = u - d.uc;
        row[u] |= static_cast<uint8_t>(du * du + dv * dv <= d.r * d.r);
      }
    }
  }
}

}  // namespace

std::vector<uint8_t> ModelSilhouette(const HandModel& model, const HandPose& theta,
                                     const CameraIntrinsics& camera) {
  std::vector<uint8_t> mask(static_cast<size_t>(camera.width) * camera.height, 0);
  DrawDisks(Disks(model, theta, camera), {0, 0, camera.width - 1, camera.height - 1}, mask.data());
  return mask;
}

double ModelSilhouetteIoU(const HandModel& model, const HandPose& theta,
                          const CameraIntrinsics& camera, const std::vector<uint8_t>& data) {
  if (data.size() != static_cast<size_t>(camera.width) * camera.height)
    throw std::invalid_argument(fmt::format("ModelSilhouetteIoU: a mask of {} pixels, not {}x{}",
                                            data.size(), camera.width, camera.height));
  const std::vector<Disk> disks = Disks(model, theta, camera);
  const PixelBox box = BoxOf(disks);
  if (box.empty()) return 0.0;  // no model pixel: no intersection
  const uint8_t* pd = data.data();
  uint32_t data_pixels = 0;
  for (size_t i = 0; i < data.size(); ++i) data_pixels += pd[i] != 0;
  const int width = box.u1 - box.u0 + 1;
  std::vector<uint8_t> mask(static_cast<size_t>(width) * (box.v1 - box.v0 + 1), 0);
  DrawDisks(disks, box, mask.data());
  uint32_t inter = 0, model_pixels = 0;
  for (int v = box.v0; v <= box.v1; ++v) {
    const uint8_t* m = mask.data() + static_cast<size_t>(v - box.v0) * width;
    const uint8_t* d = pd + static_cast<size_t>(v) * camera.width + box.u0;
    for (int u = 0; u < width; ++u) inter += m[u] & (d[u] != 0), model_pixels += m[u];
  }
  const uint32_t uni = model_pixels + data_pixels - inter;
  return uni > 0 ? static_cast<double>(inter) / uni : 0.0;
}

PixelBox ModelSilhouetteBox(const HandModel& model, const HandPose& theta,
                            const CameraIntrinsics& camera) {
  return BoxOf(Disks(model, theta, camera));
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
