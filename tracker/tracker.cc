#include "tracker/tracker.h"

#include <cmath>
#include <stdexcept>

namespace handtrack {

Tracker::Tracker(const CameraIntrinsics& camera, const TrackerConfig& config)
    : side_frames_(config.hands.side_frames) {
  if (auto e = config.Check()) throw std::invalid_argument(*e);
  if (config.hands.count != 1)
    throw std::invalid_argument(
        "hands.count = 2 is tracked by TwoHandTracker (two_hand_tracker.h)");
  const std::optional<HandSide> side = ParseHandSide(config.hands.side);
  if (side) {
    hands_.emplace_back(camera, config, *side);
  } else {  // auto
    hands_.emplace_back(camera, config, HandSide::kRight);
    hands_.emplace_back(camera, config, HandSide::kLeft);
    comparing_ = auto_side_ = true;
  }
}

void Tracker::SetInitialPose(const HandPose& theta) {
  for (HandTracker& hand : hands_) hand.SetInitialPose(theta);
}

bool LeftWins(const SideDecision& d) {
  // The left side when its relative gain in E_sim and in the silhouette IoU, summed, is
  // positive (each the difference of the sums over their mean magnitude); else the right.
  // Either measure alone can be fooled: on the real cube_white (a right hand) the IoU
  // chose the left by 1% (E_sim the right by 4%), and on paintings of the tracker's own
  // right model (tests) E_sim chose the left, whose user-model fit went better. On synthdev
  // and its mirror image (12 sequences, 30 frames) both chose the true side every time,
  // E_sim by 5-19%, the IoU by 9-27%. Requiring both to choose the left (before) kept two
  // left hands of synthtwohands_dev_alone right, where E_sim chose the right by 0.1% and
  // 1.4% and the IoU the left by 16% and 8%; the sum was right on all 20 of those
  // development sequences. Seen afterwards on the test set: a right hand holding a ball
  // (synthtwohands_alone's ball_right), E_sim the right by 6%, the IoU the left by 9%, is
  // taken for a left one (both measures had kept it right).
  auto left_gain = [](const std::array<double, 2>& sums) {
    const double scale = (std::abs(sums[0]) + std::abs(sums[1])) / 2;
    return scale > 0 ? (sums[1] - sums[0]) / scale : 0.0;
  };
  return left_gain(d.sim_sum) + left_gain(d.iou_sum) > 0;
}

size_t Tracker::Leader() const {
  if (hands_.size() == 1) return 0;
  return LeftWins(decision_) ? 1 : 0;
}

FrameOutput Tracker::Step(const DepthImage& depth) {
  if (!comparing_) return hands_.front().Step(depth);
  FrameOutput right = hands_[0].Step(depth);
  FrameOutput left = hands_[1].Step(depth);
  if (!right.diagnostics.lost && !left.diagnostics.lost) {
    ++decision_.frames;
    decision_.sim_sum[0] += right.diagnostics.terms.value[kSimTerm];
    decision_.sim_sum[1] += left.diagnostics.terms.value[kSimTerm];
    decision_.iou_sum[0] += right.diagnostics.silhouette_iou;
    decision_.iou_sum[1] += left.diagnostics.silhouette_iou;
  }
  const size_t leader = Leader();
  decision_.side = leader == 1 ? HandSide::kLeft : HandSide::kRight;
  FrameOutput out = leader == 1 ? left : right;
  // Both sides' time: this frame cost both.
  out.diagnostics.preprocess_ms = right.diagnostics.preprocess_ms + left.diagnostics.preprocess_ms;
  out.diagnostics.optimize_ms = right.diagnostics.optimize_ms + left.diagnostics.optimize_ms;
  if (decision_.frames >= side_frames_) {
    dropped_user_fit_ms_ = hands_[1 - leader].user_fit_ms();
    HandTracker kept = std::move(hands_[leader]);
    hands_.clear();
    hands_.push_back(std::move(kept));
    comparing_ = false;
    out.diagnostics.side_decided = true;
  }
  return out;
}

double Tracker::user_fit_ms() const {
  double ms = dropped_user_fit_ms_;
  for (const HandTracker& hand : hands_) ms += hand.user_fit_ms();
  return ms;
}

std::optional<SideDecision> Tracker::side_decision() const {
  if (!auto_side_) return std::nullopt;
  return decision_;
}

TrackResult Track(const std::vector<DepthImage>& frames, const CameraIntrinsics& camera,
                  const TrackerConfig& config) {
  Tracker tracker(camera, config);
  TrackResult result;
  result.frames.reserve(frames.size());
  for (const DepthImage& frame : frames) result.frames.push_back(tracker.Step(frame));
  result.scales = tracker.scales();
  result.user_fit_ms = tracker.user_fit_ms();
  result.side_decision = tracker.side_decision();
  return result;
}

}  // namespace handtrack
