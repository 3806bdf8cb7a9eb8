// How a method's failure detector did against the labels, after the run: a frame whose
// error is over kFailureMm (25 mm, the paper's Table 1 threshold) failed; of those, the
// ones where the method did not even try to recover were missed by its detector (for the
// project's tracker: the silhouette fitted, often a finger in the place of its neighbour).
// The method never sees this: it is computed from the errors and the frames' flags.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "eval/evaluation.h"

namespace handtrack::eval {

inline constexpr double kFailureMm = 25;

struct FailureDetection {
  int scored_frames = 0;  // frames with an error (labelled)
  int failed = 0;         // of them, error > kFailureMm
  int failed_tried = 0;   // failed, recovery tried (and not enough)
  int failed_missed = 0;  // failed, recovery not tried
};

FailureDetection ScoreFailureDetection(const std::vector<SequenceRun>& sequences);
nlohmann::json FailureDetectionJson(const FailureDetection& d);

}  // namespace handtrack::eval
