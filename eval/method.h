// What the evaluation runner needs of a method: fingertips and timings per frame.
#pragma once

#include <functional>
#include <memory>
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

// One method on one sequence, given the frames in order. The evaluation decodes each
// frame once and hands it to every method in turn.
class SequenceRunner {
 public:
  virtual ~SequenceRunner() = default;
  virtual MethodFrame Step(const DepthImage& depth) = 0;
  // Per-sequence facts after the last frame, e.g. the user model's scales.
  virtual nlohmann::json Info() const { return nlohmann::json::object(); }
};

struct Method {
  std::string name;
  nlohmann::json config;  // recorded in every result file
  // A runner for a sequence (its name, camera and frame count; not its labels).
  std::function<std::unique_ptr<SequenceRunner>(const datasets::Sequence&)> start;
};

}  // namespace handtrack::eval
