#include "tracker/other_hand.h"

namespace handtrack {

OtherHand PosedOtherHand(const HandModel& model, const HandPose& theta) {
  OtherHand other;
  other.centre_in_camera = GaussianCentres(model, ForwardKinematics(model.shape, theta));
  for (const ModelGaussian& g : model.gaussians) other.sigma_mm.push_back(g.sigma_mm);
  return other;
}

}  // namespace handtrack
