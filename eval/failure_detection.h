// How a method's failure detector did against the labels, after the run: a frame whose
// error is over kFailureMm (25 mm, the paper's Table 1 threshold) failed; of those, the
// ones where the method did not even try to recover were missed by its detector (for the
// project's tracker: the silhouette fitted, often a finger in the place of its neighbour).
// The method never sees this: it is computed from the errors, the frames' flags and
// SequenceRun::failure_kinds.
#pragma once

#include <nlohmann/json.hpp>
#include <span>

#include "eval/evaluation.h"
#include "eval/failure_kinds.h"

namespace handtrack::eval {

struct FailureDetection {
  int scored_frames = 0;  // frames with an error (labelled)
  int failed = 0;         // of them, error > kFailureMm
  int failed_tried = 0;   // failed, recovery tried (and not enough)
  int failed_missed = 0;  // failed, recovery not tried
  // The failed frames by how they failed (failure_kinds.h; index: FailureKind, kNone's
  // entry unused; a run without SequenceRun::failure_kinds counts in none), and the sum of
  // their errors over the scored frames: each kind's part of the mean error.
  std::array<int, kNumFailureKinds> kinds{};
  std::array<double, kNumFailureKinds> kinds_mean_error_mm{};
};

FailureDetection ScoreFailureDetection(std::span<const SequenceRun> sequences);
nlohmann::json FailureDetectionJson(const FailureDetection& d);

}  // namespace handtrack::eval
