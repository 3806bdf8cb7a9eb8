// Two hands, a right and a left, each with its own model and user model, in one objective
// (hands.count = 2). Per frame the right hand is stepped (hand_tracker.h) with the left
// hand held fixed at its last pose, then the left with the right held at its new one: a
// block-coordinate ascent of the joint E, in which the hands share the data through the
// cross terms of other_hand.h (E_sim: data one hand explains pays the other nothing; E_col:
// the hands repel), not through a split of the image. Each hand cuts its forearm and the
// other's near their axes only, searches its blob (first frame, recovery) outside the
// other's silhouette, and recovers on its own.
//
// The first frame with data must show the hands apart, side by side: its valid pixels are
// split in two by 2-means on their 3D points, the right hand the cluster on the image's
// left (as a person facing the camera holds them); on that frame each hand sees only its
// cluster. Once both hands track, the frame is preprocessed once for both (SharedFrame),
// each hand fitted to its part near its prediction; a hand filters the frame again on its
// own only to search its blob (recovery).
#pragma once

#include <array>

#include "tracker/hand_tracker.h"

namespace handtrack {

class TwoHandTracker {
 public:
  // Throws std::invalid_argument when the config or the camera fails its Check().
  TwoHandTracker(const CameraIntrinsics& camera, const TrackerConfig& config);

  // The right hand's output [0], then the left's [1]. Throws std::invalid_argument when the
  // frame's size is not the camera's.
  std::array<FrameOutput, 2> Step(const DepthImage& depth);

  const HandTracker& hand(HandSide side) const { return hands_[side == HandSide::kLeft]; }

 private:
  OtherHandInFrame View(size_t hand, const HandPose& theta) const;
  // Once both hands track: into shared_, the frame filtered, both forearms cut at the
  // hands' predicted wrists, its mixture and data silhouette.
  void Share(const DepthImage& depth);
  // On the first frame: each hand's region.
  void SplitFirstFrame(const DepthImage& depth);

  CameraIntrinsics camera_;
  TrackerConfig config_;
  std::array<HandTracker, 2> hands_;   // right, left
  std::optional<HandPose> left_pose_;  // the left hand's last pose, once it has one
  // The frame as Share leaves it, and the image it cuts: kept from frame to frame so that
  // their buffers are reused (a fresh image a frame cost more than copying it).
  SharedFrame shared_;
  DepthImage shared_cut_;
};

}  // namespace handtrack
