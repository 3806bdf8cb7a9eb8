// What the evaluation runner needs of a method: fingertips and timings per frame, of one
// hand or of two.
//
// A method is given the camera and the depth frames, nothing else: the labels go to the
// scorer alone (evaluation.cc), so a method cannot fit to them, even by mistake. This
// header does not include the label types (datasets/dexter_reader.h) for that reason, and
// tests/method_test.cc fails to compile if a method can reach a label through it.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "eval/fingertips.h"
#include "tracker/depth_image.h"
#include "tracker/hand_side.h"
#include "tracker/user_model_fit.h"

namespace handtrack::eval {

// The pose of this project's hand model (tracker/hand_model.h) in a frame, for methods
// that fit it: what the pictures draw (MakeHandModel(scales) posed by theta) and what
// `track` writes per frame.
struct ModelPose {
  HandPose theta = HandPose::Zero();
  UserScales scales;
};

// A method's second hand in a frame (a method that tracks two): the same per-hand facts as
// MethodFrame's own hand.
struct SecondHand {
  Fingertips tips_in_camera;
  std::optional<ModelPose> model;
  bool lost = false;
  std::optional<double> silhouette_iou;
};

// What a method gives for a frame: its hand (the fields from tips_in_camera to lost and
// silhouette_iou), and, for a method that tracks two hands, the other (second_hand). The
// times and the recovery flags are the frame's, both hands together.
struct MethodFrame {
  Fingertips tips_in_camera;
  std::optional<ModelPose> model;  // empty for a method without this project's hand model
  double preprocess_ms = 0;
  double optimize_ms = 0;
  bool lost = false;            // the method itself reports it has no hand in this frame
  bool recovery_tried = false;  // the method suspected a failure and tried to restart
  bool reinitialised = false;   // ... and did restart
  // Which of its failure triggers fired, when the method says (the tracker: the names of
  // tracker/failure_detector.h's AlarmNames, "+"-joined; of two hands, either hand's).
  std::string alarms;
  std::optional<double> silhouette_iou;  // the method's own fit to the data, when it has one
  // Iterations of the method's optimiser on this frame, when it has one (the tracker: of
  // the run whose pose it gave; 10, 30 after a second look, 60 on the first frame).
  std::optional<int> iterations;
  // Which hand the fields above are of, when the method says (the tracker does). A method
  // that does not say is scored against a sequence's single-hand labels (Sequence::labels:
  // the only hand's, or of two hands the right one's), as before hands had sides.
  std::optional<HandSide> side;
  // The other side's hand (OtherSide(*side); `side` must be set), for a method that tracks
  // two hands; empty for a single-hand method.
  std::optional<SecondHand> second_hand;
  double frame_ms() const { return preprocess_ms + optimize_ms; }
};

// What a method is told of a sequence before its first frame. No labels, no paths (a
// folder would lead to the label files), no axis check (it is computed from the labels).
struct SequenceInput {
  std::string name;
  CameraIntrinsics camera;
  size_t frame_count = 0;  // frames that SequenceRunner::Step will be given
};

// One method on one sequence, given the frames in order. The evaluation decodes each
// frame once and hands it to every method in turn (the order rotating frame by frame).
class SequenceRunner {
 public:
  virtual ~SequenceRunner() = default;
  virtual MethodFrame Step(const DepthImage& depth) = 0;
  // Per-sequence facts after the last frame, e.g. the user model's scales.
  virtual nlohmann::json Info() const { return nlohmann::json::object(); }
};

struct Method {
  std::string name;
  std::string description;  // what the row is, in a line (the report's legend); may be empty
  nlohmann::json config;    // recorded in every result file
  // A runner for a sequence.
  std::function<std::unique_ptr<SequenceRunner>(const SequenceInput&)> start;
};

}  // namespace handtrack::eval
