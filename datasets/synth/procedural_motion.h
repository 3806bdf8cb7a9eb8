// Procedural hand motion for the development set (synth_dev.h): motion that is not Dexter
// 1's, built from keyframes of the subject's own joints (subject_pose.h).
//
// Articulation: a schedule of primitives (flexion waves, spreads, pinches of the thumb with
// each finger, counting, fists), each a few keyframes reached with minimum-jerk
// transitions; a sequence's theme is drawn more often than the others. Global motion:
// waypoints of the palm's position and of the hand's rotation (in-plane turns, tilts, the
// palm turned sideways, now and then a fast turn of up to 100 deg), reached with
// a spline through them. Like Dexter 1, the first `slow_frames` frames move at
// about half the speed of the rest. `global_pace` speeds the global motion up (the same
// waypoints, reached that many times sooner).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/synth/subject_hand.h"

namespace handtrack::datasets {

struct MotionOptions {
  int frames = 520;
  int slow_frames = 250;
  double fps = 25;
  std::string theme = "mixed";  // one of MotionThemes()
  double global_pace = 1;       // > 0: 1.5 moves the palm about as fast as Dexter 1's labels
};

const std::vector<std::string>& MotionThemes();  // waves, spreads, pinches, counting, fists, mixed

// One pose per frame, within the subject's joint limits; the same seed gives the same
// motion. Throws std::invalid_argument for an unknown theme or a global_pace that is not
// finite and > 0.
std::vector<SubjectPose> ProceduralMotion(const SubjectHand& subject, const MotionOptions& options,
                                          uint64_t seed);

}  // namespace handtrack::datasets
