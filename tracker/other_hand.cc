#include "tracker/other_hand.h"

#include <algorithm>
#include <cmath>

namespace handtrack {

OtherHand PosedOtherHand(const HandModel& model, const SkeletonPose& pose) {
  OtherHand other;
  other.centre_in_camera = GaussianCentres(model, pose);
  for (const ModelGaussian& g : model.gaussians) other.sigma_mm.push_back(g.sigma_mm);
  return other;
}

std::vector<double> OcclusionWeights(const HandModel& model, const HandPose& theta,
                                     const OtherHand& other, const CameraIntrinsics& camera) {
  const std::vector<Eigen::Vector3d> centres =
      GaussianCentres(model, ForwardKinematics(model.shape, theta));
  const double focal = camera.MeanFocal();
  std::vector<double> in_view(centres.size(), 1.0);
  for (size_t j = 0; j < centres.size(); ++j) {
    const Eigen::Vector3d& cj = centres[j];
    const double sigma_j = model.gaussians[j].sigma_mm;
    if (!(cj.z() >= 1.0)) continue;
    const double uj = camera.fx * cj.x() / cj.z() + camera.cx,
                 vj = camera.fy * cj.y() / cj.z() + camera.cy, sj = sigma_j * focal / cj.z();
    double hidden = 0;
    for (size_t k = 0; k < other.centre_in_camera.size(); ++k) {
      const Eigen::Vector3d& ck = other.centre_in_camera[k];
      const double sigma_k = other.sigma_mm[k];
      // Its near surface (z - sigma) in front of this one's by more than the pair's window.
      if (!(ck.z() >= 1.0) || ck.z() - sigma_k >= cj.z() - sigma_j - (sigma_j + sigma_k)) continue;
      const double uk = camera.fx * ck.x() / ck.z() + camera.cx,
                   vk = camera.fy * ck.y() / ck.z() + camera.cy, sk = sigma_k * focal / ck.z();
      const double s2 = sj * sj + sk * sk, r2 = (uj - uk) * (uj - uk) + (vj - vk) * (vj - vk);
      hidden += 2 * sk * sk / s2 * std::exp(-0.5 * r2 / s2);
    }
    in_view[j] = std::clamp(1.0 - hidden, 0.0, 1.0);
  }
  return in_view;
}

}  // namespace handtrack
