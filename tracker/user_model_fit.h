// User-specific model (the paper's Sec. 5): a greedy search over four scales of the
// default model — hand length, width, depth (along the palm normal) and Gaussian sigma —
// each over a fixed range. Each candidate's pose is refined by a few iterations of E, and
// the candidates are compared by the silhouette IoU of model and data (silhouette.h):
// E_sim itself grows with the model's size and sigma whether or not data supports it, so
// maximising E over the scales would always pick the largest.
#pragma once

#include "tracker/gradient_ascent.h"
#include "tracker/tracker_config.h"

namespace handtrack {

struct UserScales {
  double length = 1, width = 1, depth = 1, sigma = 1;
};

HandModel MakeHandModel(const UserScales& scales);

struct UserFitResult {
  UserScales scales;
  HandPose theta;  // pose found with the fitted model
  ObjectiveTerms terms;
  double score = 0;     // silhouette IoU of the fitted model (E with compare_by_energy)
  int evaluations = 0;  // candidate models tried
};

// `context` supplies image, camera and objective options; its model is replaced by each
// candidate in turn. `data_silhouette` is DataSilhouette of the image the mixture was
// built from.
UserFitResult FitUserModel(const ObjectiveContext& context,
                           const std::vector<uint8_t>& data_silhouette, const HandPose& start,
                           const TrackerConfig& config);

}  // namespace handtrack
