#include "eval/tracker_method.h"

#include "eval/config_io.h"
#include "tracker/tracker.h"

namespace handtrack::eval {
namespace {

class TrackerRunner : public SequenceRunner {
 public:
  TrackerRunner(const CameraIntrinsics& camera, const TrackerConfig& config)
      : tracker_(camera, config) {}

  MethodFrame Step(const DepthImage& depth) override {
    const FrameOutput out = tracker_.Step(depth);
    MethodFrame f;
    for (int k = 0; k < 5; ++k) f.tips_in_camera[k] = out.fingertips_in_camera[k];
    f.model = ModelPose{out.theta, tracker_.scales()};
    f.preprocess_ms = out.diagnostics.preprocess_ms;
    f.optimize_ms = out.diagnostics.optimize_ms;
    f.lost = out.diagnostics.lost;
    f.recovery_tried = out.diagnostics.recovery_tried;
    f.reinitialised = out.diagnostics.reinitialised;
    if (!f.lost) f.silhouette_iou = out.diagnostics.silhouette_iou;
    lost_ += f.lost, tried_ += f.recovery_tried, reinitialised_ += f.reinitialised;
    return f;
  }

  nlohmann::json Info() const override {
    const UserScales& s = tracker_.scales();
    nlohmann::json info = {
        {"user_scales",
         {{"length", s.length}, {"width", s.width}, {"depth", s.depth}, {"sigma", s.sigma}}},
        {"side", HandSideName(s.side)},
        {"user_fit_ms", tracker_.user_fit_ms()},
        {"lost_frames", lost_},
        {"recovery_tried_frames", tried_},
        {"reinitialised_frames", reinitialised_}};
    if (const auto d = tracker_.side_decision()) {
      info["side_decision"] = {{"side", HandSideName(d->side)},
                               {"frames", d->frames},
                               {"sim_sum", {{"right", d->sim_sum[0]}, {"left", d->sim_sum[1]}}},
                               {"iou_sum", {{"right", d->iou_sum[0]}, {"left", d->iou_sum[1]}}}};
    }
    return info;
  }

 private:
  Tracker tracker_;
  int lost_ = 0, tried_ = 0, reinitialised_ = 0;
};

}  // namespace

Method TrackerMethod(const TrackerConfig& config, const std::string& name) {
  Method m;
  m.name = name;
  m.config = ConfigToJson(config);
  m.start = [config](const SequenceInput& input) {
    return std::make_unique<TrackerRunner>(input.camera, config);
  };
  return m;
}

}  // namespace handtrack::eval
