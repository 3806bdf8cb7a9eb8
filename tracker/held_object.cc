#include "tracker/held_object.h"

#include <cmath>

#include "tracker/objective.h"

namespace handtrack {

OtherHand HeldObject::Posed(const Eigen::Isometry3d& camera_from_palm) const {
  OtherHand out;
  out.centre_in_camera.reserve(centre_in_palm.size());
  for (const Eigen::Vector3d& p : centre_in_palm)
    out.centre_in_camera.push_back(camera_from_palm * p);
  out.sigma_mm = sigma_mm;
  return out;
}

HeldObject FindHeldObject(const HandModel& model, const HandPose& theta, const ImageMixture& image,
                          const CameraIntrinsics& camera, const HeldObjectOptions& options) {
  HeldObject object;
  if (options.radius_mm <= 0) return object;
  const SkeletonPose pose = ForwardKinematics(model.shape, theta);
  const std::vector<Eigen::Vector3d> centres = GaussianCentres(model, pose);
  std::vector<ModelProjection> projected;
  for (size_t j = 0; j < centres.size(); ++j)
    projected.push_back(ProjectModelGaussian(camera, centres[j], model.gaussians[j].sigma_mm));
  const Eigen::Isometry3d& camera_from_palm = pose.camera_from_bone[kPalmBone];
  const Eigen::Isometry3d palm_from_camera = camera_from_palm.inverse();
  // Halfway from the wrist to the middle finger's base (the hand frame: hand_skeleton.h).
  const Eigen::Vector3d palm_centre = 0.5 * model.shape.fingers[kMiddle].base_in_hand;
  for (const ImageGaussian& g : image.gaussians) {
    const Eigen::Vector3d in_palm = palm_from_camera * g.point_in_camera;
    if ((in_palm - palm_centre).norm() > options.radius_mm || in_palm.z() > -options.front_mm)
      continue;
    bool explained = false;
    for (size_t j = 0; j < projected.size() && !explained; ++j) {
      const ModelProjection& p = projected[j];
      const double du = g.u_px - p.u_px, dv = g.v_px - p.v_px;
      explained = p.visible && du * du + dv * dv < 4 * p.sigma_px * p.sigma_px &&
                  std::abs(g.depth_mm - p.depth_mm) < 2 * model.gaussians[j].sigma_mm;
    }
    if (explained) continue;
    object.centre_in_palm.push_back(in_palm);
    object.sigma_mm.push_back(g.sigma_px * g.depth_mm / camera.MeanFocal());
  }
  double area_mm2 = 0;  // each cell's: its side is sqrt(2) sigma
  for (double sigma : object.sigma_mm) area_mm2 += 2 * sigma * sigma;
  if (area_mm2 < options.min_area_mm2) return {};
  return object;
}

}  // namespace handtrack
