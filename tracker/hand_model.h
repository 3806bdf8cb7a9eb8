// The tracker's hand model: isotropic 3D Gaussians rigidly attached to the bones of the
// kinematic skeleton (hand_skeleton.h), whose 1-sigma spheres fill the palm and phalanges.
//
// Fingertip (for scoring): the point of the fingertip Gaussian's 1-sigma sphere nearest to
// the camera centre, c - sigma * c / |c|, where c is the end of the distal bone. The
// synthetic benchmark defines its ground truth the same way on its own surface.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "tracker/hand_skeleton.h"

namespace handtrack {

struct ModelGaussian {
  int bone;
  Eigen::Vector3d offset_in_bone;  // mm, in the bone's frame
  double sigma_mm;
  int finger;  // -1 for the palm, else 0..4: E_col only pairs Gaussians of different fingers
  bool forearm = false;  // the wrist and forearm start: in the objective, not in HandOnly
};

struct HandModel {
  HandShape shape;
  std::vector<ModelGaussian> gaussians;
  std::array<int, kNumFingers> tip_gaussian{};  // index of each finger's fingertip Gaussian
};

// The default model: DefaultHandShape with Gaussians laid out along each bone, scaled by
// the user-specific scales (1 = default): lengths along the hand, widths across it,
// thickness along the palm normal, every sigma, and the digits' bones alone
// (HandShape::Scaled). A left hand (side) is the right one's mirror image (hand_skeleton.h).
HandModel MakeHandModel(double length_scale = 1, double width_scale = 1, double depth_scale = 1,
                        double sigma_scale = 1, HandSide side = HandSide::kRight,
                        double finger_length_scale = 1);

// Centres of all model Gaussians in the camera frame.
std::vector<Eigen::Vector3d> GaussianCentres(const HandModel& model, const SkeletonPose& pose);

// The five fingertips (thumb..little) on the model surface, camera frame.
std::array<Eigen::Vector3d, kNumFingers> ModelFingertips(const HandModel& model,
                                                         const SkeletonPose& pose);

// The model without its forearm Gaussians: the hand alone, for scoring against a hand mask
// (which ends at the wrist).
HandModel HandOnly(const HandModel& model);

// Mean of the palm bone's Gaussian centres (palm and wrist), hand frame.
Eigen::Vector3d PalmCentreInHand(const HandModel& model);

}  // namespace handtrack
