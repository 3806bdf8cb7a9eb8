#include "tracker/hand_model.h"

namespace handtrack {

HandModel MakeHandModel(double length_scale, double width_scale, double depth_scale,
                        double sigma_scale, HandSide side, double finger_length_scale) {
  HandModel m;
  m.shape =
      DefaultHandShape(side).Scaled(length_scale, width_scale, depth_scale, finger_length_scale);
  auto add = [&](int bone, Eigen::Vector3d offset, double sigma, int finger, bool forearm = false) {
    m.gaussians.push_back({bone, offset, sigma * sigma_scale, finger, forearm});
  };
  // Palm: three rows under the four finger bases, from the wrist to the knuckles.
  for (int row = 0; row < 3; ++row) {
    const double y = (-22.0 - 22.0 * row) * length_scale;
    for (int f = kIndex; f <= kLittle; ++f) {
      add(kPalmBone, {m.shape.fingers[f].base_in_hand.x(), y, 0}, 11.0, -1);
    }
  }
  // Wrist and the start of the forearm, rigid with the palm: the forearm is in view in
  // desktop recordings, and without these the palm slides down onto it.
  for (double y : {12.0, 38.0}) {
    for (double x : {-13.0, 11.0}) {
      add(kPalmBone, {MirrorSign(side) * x * width_scale, y * length_scale, 0}, 13.0, -1, true);
    }
  }
  // Fingers: two Gaussians per phalanx; the last one sits at the end of the distal bone.
  const double sigma_finger[3] = {9.0, 8.0, 7.5};
  const double sigma_thumb[3] = {12.0, 9.5, 8.5};
  for (int f = 0; f < kNumFingers; ++f) {
    const auto& len = m.shape.fingers[f].length_mm;
    const double* sigma = f == kThumb ? sigma_thumb : sigma_finger;
    for (int k = 0; k < 3; ++k) {
      const double t0 = k == 2 ? 0.2 : 0.25, t1 = k == 2 ? 1.0 : 0.8;
      add(FingerBone(f, k), {0, -t0 * len[k], 0}, sigma[k], f);
      add(FingerBone(f, k), {0, -t1 * len[k], 0}, sigma[k], f);
    }
    m.tip_gaussian[f] = static_cast<int>(m.gaussians.size()) - 1;
  }
  return m;
}

std::vector<Eigen::Vector3d> GaussianCentres(const HandModel& model, const SkeletonPose& pose) {
  std::vector<Eigen::Vector3d> centres;
  centres.reserve(model.gaussians.size());
  for (const ModelGaussian& g : model.gaussians)
    centres.push_back(pose.camera_from_bone[g.bone] * g.offset_in_bone);
  return centres;
}

std::array<Eigen::Vector3d, kNumFingers> ModelFingertips(const HandModel& model,
                                                         const SkeletonPose& pose) {
  std::array<Eigen::Vector3d, kNumFingers> tips;
  for (int f = 0; f < kNumFingers; ++f) {
    const ModelGaussian& g = model.gaussians[model.tip_gaussian[f]];
    const Eigen::Vector3d c = pose.camera_from_bone[g.bone] * g.offset_in_bone;
    tips[f] = c - g.sigma_mm * c.normalized();
  }
  return tips;
}

HandModel HandOnly(const HandModel& model) {
  HandModel hand{model.shape, {}, {}};
  std::vector<int> index_in_hand(model.gaussians.size(), -1);
  for (size_t j = 0; j < model.gaussians.size(); ++j) {
    if (model.gaussians[j].forearm) continue;
    index_in_hand[j] = static_cast<int>(hand.gaussians.size());
    hand.gaussians.push_back(model.gaussians[j]);
  }
  for (int f = 0; f < kNumFingers; ++f) hand.tip_gaussian[f] = index_in_hand[model.tip_gaussian[f]];
  return hand;
}

Eigen::Vector3d PalmCentreInHand(const HandModel& model) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (const ModelGaussian& g : model.gaussians) {
    if (g.bone == kPalmBone) sum += g.offset_in_bone, ++n;
  }
  return n > 0 ? Eigen::Vector3d(sum / n) : Eigen::Vector3d::Zero();
}

}  // namespace handtrack
