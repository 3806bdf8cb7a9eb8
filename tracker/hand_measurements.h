// A hand model's size in the measurements anthropometry uses (and the synthetic
// benchmark's subjects are drawn by: datasets/synth/subject_hand.h), read off the model's
// skeleton and its Gaussians' 1-sigma spheres: what the user-specific fit made of a hand,
// in millimetres a reader can check against the hand's own.
#pragma once

#include "tracker/hand_model.h"

namespace handtrack {

struct HandMeasurements {
  double hand_length_mm = 0;       // wrist joint to the middle fingertip (its 1-sigma sphere's end)
  double palm_length_mm = 0;       // wrist joint to the middle finger's base (MCP) joint
  double palm_width_mm = 0;        // across the palm's Gaussians' 1-sigma spheres (not the thumb's)
  double finger_thickness_mm = 0;  // 2 sigma of the middle finger's proximal Gaussians
};

HandMeasurements MeasureHandModel(const HandModel& model);

}  // namespace handtrack
