#include "eval/baseline.h"

#include <chrono>
#include <optional>

#include "tracker/hand_blob.h"
#include "tracker/hand_model.h"

namespace handtrack::eval {
namespace {

class BaselineRunner : public SequenceRunner {
 public:
  BaselineRunner(const CameraIntrinsics& camera, double near_mm, double far_mm)
      : camera_(camera), near_mm_(near_mm), far_mm_(far_mm) {}

  MethodFrame Step(const DepthImage& depth) override {
    if (held_) {
      MethodFrame f = *held_;
      f.preprocess_ms = 0;
      return f;
    }
    const auto start = std::chrono::steady_clock::now();
    const HandBlob blob = FindHandBlob(depth, camera_, near_mm_, far_mm_);
    HandPose theta = HandPose::Zero();
    // No blob: the rest pose at a typical distance on the optical axis.
    const Eigen::Vector3d palm =
        blob.pixels > 0 ? blob.centroid_in_camera : Eigen::Vector3d(0, 0, 350);
    const HandModel model = MakeHandModel();
    theta.head<3>() = palm - PalmCentreInHand(model);
    const auto tips = ModelFingertips(model, ForwardKinematics(model.shape, theta));
    MethodFrame frame;
    for (int f = 0; f < kNumFingers; ++f) frame.tips_in_camera[f] = tips[f];
    frame.model = ModelPose{theta, UserScales{}};
    frame.lost = blob.pixels == 0;
    frame.preprocess_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    held_ = frame;
    return frame;
  }

 private:
  CameraIntrinsics camera_;
  double near_mm_, far_mm_;
  std::optional<MethodFrame> held_;  // the first frame's result, held for the rest
};

}  // namespace

Method RestPoseBaseline(double near_mm, double far_mm) {
  Method m;
  m.name = "baseline";
  m.description =
      "an open-hand rest pose held at the centroid of the first frame's hand blob: what doing "
      "nothing scores";
  m.config = {{"method", "rest-pose baseline"}, {"range_mm", {near_mm, far_mm}}};
  m.start = [near_mm, far_mm](const SequenceInput& input) {
    return std::make_unique<BaselineRunner>(input.camera, near_mm, far_mm);
  };
  return m;
}

}  // namespace handtrack::eval
