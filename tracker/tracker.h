// The tracker: frames and a config in, poses and per-frame diagnostics out. Deterministic
// (the same frames and config give bit-identical poses), no I/O, no global state.
//
// It tracks one hand (hand_tracker.h says how, frame by frame). hands.side = right or
// left: a model of that side. hands.side = auto: a right and a left model each track the
// hand on their own for the first hands.side_frames frames with a hand in range; the left
// is kept when its model explained the data better over them by both the summed E_sim and
// the summed silhouette IoU, else the right; the other is dropped. Until then each frame's
// output is that of the side ahead so far. (One frame cannot tell: a hand's back looks
// like the other hand's palm. Over frames the fingers flex towards the palm.)
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "tracker/hand_tracker.h"

namespace handtrack {

// How hands.side = auto chose.
struct SideDecision {
  HandSide side = HandSide::kRight;
  int frames = 0;                   // compared over this many frames with a hand
  std::array<double, 2> sim_sum{};  // summed E_sim of the right [0] and the left [1] model
  std::array<double, 2> iou_sum{};  // summed silhouette IoU, likewise
};

// Whether the left model won the comparison (tracker.cc says by what rule).
bool LeftWins(const SideDecision& decision);

class Tracker {
 public:
  // Throws std::invalid_argument when the config or the camera fails its Check().
  Tracker(const CameraIntrinsics& camera, const TrackerConfig& config);

  // Throws std::invalid_argument when the frame's size is not the camera's.
  FrameOutput Step(const DepthImage& depth);

  // Starts the first frame from this pose instead of the rest-pose hypotheses (for
  // experiments: recovery from a wrong start, or an initial pose given by the user).
  void SetInitialPose(const HandPose& theta);

  // Of the side kept (while auto still compares, of the side ahead).
  const UserScales& scales() const { return hands_[Leader()].scales(); }
  const HandModel& model() const { return hands_[Leader()].model(); }
  double user_fit_ms() const;
  int held_object_gaussians() const { return hands_[Leader()].held_object_gaussians(); }
  // hands.side = auto: the decision, once made (or, for a sequence shorter than
  // hands.side_frames, the side ahead at its end); empty for a fixed side.
  std::optional<SideDecision> side_decision() const;

 private:
  size_t Leader() const;

  std::vector<HandTracker> hands_;  // one, or while auto compares, right [0] and left [1]
  bool auto_side_ = false;          // hands.side = auto
  bool comparing_ = false;          // ... and not yet decided
  SideDecision decision_;
  double dropped_user_fit_ms_ = 0;  // spent by the side that was dropped
  int side_frames_ = 0;
};

struct TrackResult {
  std::vector<FrameOutput> frames;
  UserScales scales;
  double user_fit_ms = 0;
  std::optional<SideDecision> side_decision;
};

TrackResult Track(const std::vector<DepthImage>& frames, const CameraIntrinsics& camera,
                  const TrackerConfig& config);

}  // namespace handtrack
