// What the evaluation runner needs of a method: fingertips and timings per frame.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "datasets/dexter_reader.h"
#include "eval/metrics.h"

namespace handtrack::eval {

struct MethodFrame {
  Fingertips tips_in_camera;
  double preprocess_ms = 0;
  double optimize_ms = 0;
  bool lost = false;           // the method itself reports it has no hand in this frame
  bool recovery_tried = false;  // the method suspected a failure and tried to restart
  bool reinitialised = false;   // ... and did restart
  std::optional<double> silhouette_iou;  // the method's own fit to the data, when it has one
  double frame_ms() const { return preprocess_ms + optimize_ms; }
};

// Called after every frame with (frame index, frame count).
using FrameProgress = std::function<void(int, int)>;

struct MethodOutput {
  std::vector<MethodFrame> frames;  // one per frame of the sequence
  nlohmann::json info =
      nlohmann::json::object();  // per-sequence facts, e.g. the user model's scales
};

struct Method {
  std::string name;
  nlohmann::json config;  // recorded in every result file
  std::function<MethodOutput(const datasets::Sequence&, const FrameProgress&)> run;
};

}  // namespace handtrack::eval
