// A held object: data that the hand's model does not explain on the first frame, near the
// palm and in front of its inner side (a ball in the palm), kept as Gaussians fixed in the
// palm's frame and moved with it. It enters the objective as two hands' other hand does
// (other_hand.h): the hand's Gaussians pay for overlapping it in the image (E_sim's
// self-term) and for going into it (E_col), so that the fingers do not curl onto the
// object to explain its data, which with E_sim alone explain more than straight fingers
// explain their own thin strips (README, "Recordings without labels").
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "tracker/hand_model.h"
#include "tracker/hand_pose.h"
#include "tracker/other_hand.h"
#include "tracker/preprocess.h"
#include "tracker/tracker_config.h"

namespace handtrack {

struct HeldObject {
  std::vector<Eigen::Vector3d> centre_in_palm;  // mm, the palm bone's frame
  std::vector<double> sigma_mm;
  bool empty() const { return centre_in_palm.empty(); }
  // Its Gaussians in the camera frame, with the palm at camera_from_palm.
  OtherHand Posed(const Eigen::Isometry3d& camera_from_palm) const;
};

// The image Gaussians within options.radius_mm of the palm's centre of `model` posed at
// theta, more than options.front_mm in front of the palm on its inner side (the hand
// frame's -z), and in no model Gaussian's reach: within 2 of its projected sigmas in the
// image and inside its depth window (2 sigma: E_sim's). Empty with radius_mm 0, and when
// those data cover less than options.min_area_mm2.
HeldObject FindHeldObject(const HandModel& model, const HandPose& theta, const ImageMixture& image,
                          const CameraIntrinsics& camera, const HeldObjectOptions& options);

}  // namespace handtrack
