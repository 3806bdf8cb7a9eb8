#include "eval/tracker_method.h"

#include <algorithm>
#include <array>
#include <chrono>

#include "eval/config_io.h"
#include "eval/user_model_report.h"
#include "tracker/failure_detector.h"
#include "tracker/tracker.h"
#include "tracker/two_hand_tracker.h"

namespace handtrack::eval {
namespace {

nlohmann::json ScalesJson(const UserScales& s) {
  return {{"length", s.length},
          {"width", s.width},
          {"depth", s.depth},
          {"sigma", s.sigma},
          {"fingers", s.fingers}};
}

// A frame's hand as the method frame's own (tips, model, lost, IoU), and its counts.
void CopyHand(const FrameOutput& out, const UserScales& scales, MethodFrame& f) {
  for (int k = 0; k < 5; ++k) f.tips_in_camera[k] = out.fingertips_in_camera[k];
  f.model = ModelPose{out.theta, scales};
  f.lost = out.diagnostics.lost;
  if (!f.lost) f.silhouette_iou = out.diagnostics.silhouette_iou;
  if (!f.lost) f.iterations = out.diagnostics.iterations;
  f.side = out.side;
}

// Lost, recovery-tried and re-initialised frames of one hand, and the frames each failure
// trigger fired on.
struct HandCounts {
  int lost = 0, tried = 0, reinitialised = 0;
  std::array<int, kAlarmBits.size()> alarm = {};  // in kAlarmBits' order
  void Add(const FrameDiagnostics& d) {
    lost += d.lost, tried += d.recovery_tried, reinitialised += d.reinitialised;
    for (size_t k = 0; k < kAlarmBits.size(); ++k) alarm[k] += (d.alarms & kAlarmBits[k]) != 0;
  }
  nlohmann::json AlarmJson() const {
    nlohmann::json j;
    for (size_t k = 0; k < kAlarmBits.size(); ++k)
      j[std::string(AlarmName(kAlarmBits[k]))] = alarm[k];
    return j;
  }
};

class TrackerRunner : public SequenceRunner {
 public:
  TrackerRunner(const CameraIntrinsics& camera, const TrackerConfig& config)
      : tracker_(camera, config) {}

  MethodFrame Step(const DepthImage& depth) override {
    const FrameOutput out = tracker_.Step(depth);
    MethodFrame f;
    CopyHand(out, tracker_.scales(), f);
    f.preprocess_ms = out.diagnostics.preprocess_ms;
    f.optimize_ms = out.diagnostics.optimize_ms;
    f.recovery_tried = out.diagnostics.recovery_tried;
    f.reinitialised = out.diagnostics.reinitialised;
    f.alarms = AlarmNames(out.diagnostics.alarms);
    counts_.Add(out.diagnostics);
    return f;
  }

  nlohmann::json Info() const override {
    const UserScales& s = tracker_.scales();
    nlohmann::json info = {{"user_scales", ScalesJson(s)},
                           {"user_model", UserModelJson(s)},
                           {"side", HandSideName(s.side)},
                           {"user_fit_ms", tracker_.user_fit_ms()},
                           {"held_object_gaussians", tracker_.held_object_gaussians()},
                           {"lost_frames", counts_.lost},
                           {"recovery_tried_frames", counts_.tried},
                           {"reinitialised_frames", counts_.reinitialised},
                           {"alarm_frames", counts_.AlarmJson()}};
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
  HandCounts counts_;
};

// hands.count = 2: the right hand is the frame's own, the left its second hand. The frame
// time is the whole step's wall time (the two hands' and what they are told of each other):
// preprocessing the two hands' sum, optimisation the rest. A frame tried recovery (or
// re-initialised) when either hand did.
class TwoHandRunner : public SequenceRunner {
 public:
  TwoHandRunner(const CameraIntrinsics& camera, const TrackerConfig& config)
      : tracker_(camera, config) {}

  MethodFrame Step(const DepthImage& depth) override {
    const auto start = std::chrono::steady_clock::now();
    const std::array<FrameOutput, 2> out = tracker_.Step(depth);
    const double step_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    MethodFrame f;
    CopyHand(out[0], tracker_.hand(HandSide::kRight).scales(), f);
    MethodFrame left;
    CopyHand(out[1], tracker_.hand(HandSide::kLeft).scales(), left);
    f.second_hand = SecondHand{left.tips_in_camera, left.model, left.lost, left.silhouette_iou};
    uint8_t alarms = 0;
    for (size_t h = 0; h < 2; ++h) {
      const FrameDiagnostics& d = out[h].diagnostics;
      f.preprocess_ms += d.preprocess_ms;
      f.recovery_tried |= d.recovery_tried;
      f.reinitialised |= d.reinitialised;
      alarms |= d.alarms;
      counts_[h].Add(d);
    }
    f.alarms = AlarmNames(alarms);
    f.optimize_ms = std::max(0.0, step_ms - f.preprocess_ms);
    return f;
  }

  nlohmann::json Info() const override {
    nlohmann::json hands = nlohmann::json::object();
    for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
      const HandTracker& hand = tracker_.hand(side);
      const HandCounts& c = counts_[side == HandSide::kLeft];
      hands[std::string(HandSideName(side))] = {{"user_scales", ScalesJson(hand.scales())},
                                                {"user_model", UserModelJson(hand.scales())},
                                                {"user_fit_ms", hand.user_fit_ms()},
                                                {"lost_frames", c.lost},
                                                {"recovery_tried_frames", c.tried},
                                                {"reinitialised_frames", c.reinitialised},
                                                {"alarm_frames", c.AlarmJson()}};
    }
    return {{"hands", hands}};
  }

 private:
  TwoHandTracker tracker_;
  std::array<HandCounts, 2> counts_;  // right, left
};

}  // namespace

Method TrackerMethod(const TrackerConfig& config, const std::string& name) {
  Method m;
  m.name = name;
  m.config = ConfigToJson(config);
  m.start = [config](const SequenceInput& input) -> std::unique_ptr<SequenceRunner> {
    if (config.hands.count == 2) return std::make_unique<TwoHandRunner>(input.camera, config);
    return std::make_unique<TrackerRunner>(input.camera, config);
  };
  return m;
}

}  // namespace handtrack::eval
