#include "tracker/other_hand.h"

#include <algorithm>
#include <cmath>

#include "tracker/objective.h"

namespace handtrack {

OtherHand PosedOtherHand(const HandModel& model, const SkeletonPose& pose) {
  OtherHand other;
  other.centre_in_camera = GaussianCentres(model, pose);
  for (const ModelGaussian& g : model.gaussians) other.sigma_mm.push_back(g.sigma_mm);
  return other;
}

OtherHand OtherHandInBox(const OtherHand& other, const CameraIntrinsics& camera,
                         const PixelBox& near) {
  OtherHand in;
  for (size_t k = 0; k < other.centre_in_camera.size(); ++k) {
    const ModelProjection p =
        ProjectModelGaussian(camera, other.centre_in_camera[k], other.sigma_mm[k]);
    if (!p.visible || !near.Contains(p.u_px, p.v_px)) continue;
    in.centre_in_camera.push_back(other.centre_in_camera[k]);
    in.sigma_mm.push_back(other.sigma_mm[k]);
  }
  return in;
}

std::vector<double> OcclusionWeights(const HandModel& model, const HandPose& theta,
                                     const OtherHand& other, const CameraIntrinsics& camera) {
  const std::vector<Eigen::Vector3d> centres =
      GaussianCentres(model, ForwardKinematics(model.shape, theta));
  std::vector<ModelProjection> others;
  for (size_t k = 0; k < other.centre_in_camera.size(); ++k)
    others.push_back(ProjectModelGaussian(camera, other.centre_in_camera[k], other.sigma_mm[k]));
  std::vector<double> in_view(centres.size(), 1.0);
  for (size_t j = 0; j < centres.size(); ++j) {
    const double sigma_j = model.gaussians[j].sigma_mm;
    const ModelProjection pj = ProjectModelGaussian(camera, centres[j], sigma_j);
    if (!pj.visible) continue;
    double hidden = 0;
    for (size_t k = 0; k < others.size(); ++k) {
      const ModelProjection& pk = others[k];
      // Its near surface (projected depth) in front of this one's by more than the pair's
      // depth window.
      if (!pk.visible || pk.depth_mm >= pj.depth_mm - (sigma_j + other.sigma_mm[k])) continue;
      const double s2 = pj.sigma_px * pj.sigma_px + pk.sigma_px * pk.sigma_px;
      const double du = pj.u_px - pk.u_px, dv = pj.v_px - pk.v_px;
      hidden += 2 * pk.sigma_px * pk.sigma_px / s2 * std::exp(-0.5 * (du * du + dv * dv) / s2);
    }
    in_view[j] = std::clamp(1.0 - hidden, 0.0, 1.0);
  }
  return in_view;
}

}  // namespace handtrack
