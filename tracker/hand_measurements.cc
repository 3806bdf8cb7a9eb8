#include "tracker/hand_measurements.h"

#include <algorithm>
#include <limits>

namespace handtrack {

HandMeasurements MeasureHandModel(const HandModel& model) {
  HandMeasurements m;
  // At the rest pose the hand frame is the camera's, the wrist at its origin.
  const SkeletonPose rest = ForwardKinematics(model.shape, HandPose::Zero());
  const ModelGaussian& tip = model.gaussians[model.tip_gaussian[kMiddle]];
  m.hand_length_mm = rest.tip_in_camera[kMiddle].norm() + tip.sigma_mm;
  m.palm_length_mm = model.shape.fingers[kMiddle].base_in_hand.norm();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const ModelGaussian& g : model.gaussians) {
    if (g.bone == kPalmBone && !g.forearm) {
      lo = std::min(lo, g.offset_in_bone.x() - g.sigma_mm);
      hi = std::max(hi, g.offset_in_bone.x() + g.sigma_mm);
    }
    if (g.bone == FingerBone(kMiddle, 0) && m.finger_thickness_mm == 0)
      m.finger_thickness_mm = 2 * g.sigma_mm;
  }
  if (hi > lo) m.palm_width_mm = hi - lo;
  return m;
}

}  // namespace handtrack
