#include "tracker/other_hand.h"

namespace handtrack {

OtherHand PosedOtherHand(const HandModel& model, const SkeletonPose& pose) {
  OtherHand other;
  other.centre_in_camera = GaussianCentres(model, pose);
  for (const ModelGaussian& g : model.gaussians) other.sigma_mm.push_back(g.sigma_mm);
  return other;
}

}  // namespace handtrack
