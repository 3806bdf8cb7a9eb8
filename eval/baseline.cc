#include "eval/baseline.h"

#include <chrono>

#include "tracker/hand_blob.h"
#include "tracker/hand_model.h"

namespace handtrack::eval {
namespace {

MethodOutput Run(const datasets::Sequence& seq, const FrameProgress& progress, double near_mm,
                 double far_mm) {
  const int n = static_cast<int>(seq.depth.size());
  std::vector<MethodFrame> frames(n);
  if (n == 0) return {frames};
  const auto start = std::chrono::steady_clock::now();
  const HandBlob blob = FindHandBlob(seq.depth[0], seq.camera, near_mm, far_mm);
  HandPose theta = HandPose::Zero();
  // No blob: the rest pose at a typical distance on the optical axis.
  const Eigen::Vector3d palm =
      blob.pixels > 0 ? blob.centroid_in_camera : Eigen::Vector3d(0, 0, 350);
  const HandModel model = MakeHandModel();
  theta.head<3>() = palm - PalmCentreInHand(model);
  const auto tips = ModelFingertips(model, ForwardKinematics(model.shape, theta));
  MethodFrame frame;
  for (int f = 0; f < kNumFingers; ++f) frame.tips_in_camera[f] = tips[f];
  frame.lost = blob.pixels == 0;
  frame.preprocess_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  for (int i = 0; i < n; ++i) {
    frames[i] = frame;
    if (i > 0) frames[i].preprocess_ms = 0;
    if (progress) progress(i, n);
  }
  return {frames};
}

}  // namespace

Method RestPoseBaseline(double near_mm, double far_mm) {
  Method m;
  m.name = "baseline";
  m.config = {{"method", "rest-pose baseline"}, {"range_mm", {near_mm, far_mm}}};
  m.run = [near_mm, far_mm](const datasets::Sequence& seq, const FrameProgress& progress) {
    return Run(seq, progress, near_mm, far_mm);
  };
  return m;
}

}  // namespace handtrack::eval
