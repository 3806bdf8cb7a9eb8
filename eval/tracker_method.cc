#include "eval/tracker_method.h"

#include "eval/config_io.h"
#include "tracker/tracker.h"

namespace handtrack::eval {

Method TrackerMethod(const TrackerConfig& config, const std::string& name) {
  Method m;
  m.name = name;
  m.config = ConfigToJson(config);
  m.run = [config](const datasets::Sequence& seq, const FrameProgress& progress) {
    Tracker tracker(seq.camera, config);
    MethodOutput output;
    std::vector<MethodFrame>& frames = output.frames;
    frames.reserve(seq.depth.size());
    int reinitialised = 0, tried = 0, lost = 0;
    for (size_t i = 0; i < seq.depth.size(); ++i) {
      const FrameOutput out = tracker.Step(seq.depth[i]);
      MethodFrame f;
      for (int k = 0; k < 5; ++k) f.tips_in_camera[k] = out.fingertips_in_camera[k];
      f.preprocess_ms = out.diagnostics.preprocess_ms;
      f.optimize_ms = out.diagnostics.optimize_ms;
      f.lost = out.diagnostics.lost;
      f.recovery_tried = out.diagnostics.recovery_tried;
      f.reinitialised = out.diagnostics.reinitialised;
      if (!f.lost) f.silhouette_iou = out.diagnostics.silhouette_iou;
      lost += f.lost, tried += f.recovery_tried, reinitialised += f.reinitialised;
      frames.push_back(f);
      if (progress) progress(static_cast<int>(i), static_cast<int>(seq.depth.size()));
    }
    const UserScales& s = tracker.scales();
    output.info = {
        {"user_scales",
         {{"length", s.length}, {"width", s.width}, {"depth", s.depth}, {"sigma", s.sigma}}},
        {"user_fit_ms", tracker.user_fit_ms()},
        {"lost_frames", lost},
        {"recovery_tried_frames", tried},
        {"reinitialised_frames", reinitialised}};
    return output;
  };
  return m;
}

}  // namespace handtrack::eval
