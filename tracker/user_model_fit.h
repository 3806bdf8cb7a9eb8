// User-specific model (the paper's Sec. 5): a greedy search over four scales of the
// default model — hand length, width, depth (along the palm normal) and Gaussian sigma —
// each over a fixed range. Each candidate's pose is refined by a few iterations of E, and
// the candidates are compared by the silhouette IoU of model and data (silhouette.h):
// E_sim itself grows with the model's size and sigma whether or not data supports it, so
// maximising E over the scales would always pick the largest. With user_fit.frames > 1
// the tracker refits over several tracked frames (tracker.h), so that one frame's pose
// error does not set the model of the whole sequence.
#pragma once

#include "tracker/gradient_ascent.h"
#include "tracker/tracker_config.h"

namespace handtrack {

// The user-specific model: the four scales of the default model, and which hand it is.
struct UserScales {
  double length = 1, width = 1, depth = 1, sigma = 1;
  double fingers = 1;  // the digits' lengths against the palm's (user_fit.finger_length)
  HandSide side = HandSide::kRight;
};

HandModel MakeHandModel(const UserScales& scales);

// A frame the model is fitted on: its image mixture, the silhouette of the data the
// mixture was built from (DataSilhouette), and the pose tracked there.
struct UserFitFrame {
  ImageMixture image;
  std::vector<uint8_t> data_silhouette;
  HandPose theta;
};

struct UserFitResult {
  UserScales scales;
  std::vector<HandPose> thetas;  // per frame, the pose found with the fitted model
  ObjectiveTerms terms;          // of the last frame
  double score = 0;     // mean silhouette IoU of the fitted model (E with compare_by_energy)
  int evaluations = 0;  // candidate models tried
};

// Greedy search from `start` over the four scales. A candidate's score is its mean over
// the frames, each frame's pose refined by iterations_per_candidate iterations from the
// best pose so far (the smoothness prior off: the frames are apart in time). `context`
// supplies camera and objective options; its image and model are replaced.
UserFitResult FitUserModel(const ObjectiveContext& context, const std::vector<UserFitFrame>& frames,
                           const UserScales& start, const TrackerConfig& config);

}  // namespace handtrack
