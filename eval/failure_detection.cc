#include "eval/failure_detection.h"

namespace handtrack::eval {

FailureDetection ScoreFailureDetection(const std::vector<SequenceRun>& sequences) {
  FailureDetection d;
  for (const SequenceRun& s : sequences) {
    for (size_t f = 0; f < s.errors_mm.size() && f < s.frames.size(); ++f) {
      if (!s.errors_mm[f]) continue;
      ++d.scored_frames;
      if (!(*s.errors_mm[f] > kFailureMm)) continue;
      ++d.failed;
      (s.frames[f].recovery_tried ? d.failed_tried : d.failed_missed) += 1;
    }
  }
  return d;
}

nlohmann::json FailureDetectionJson(const FailureDetection& d) {
  return {{"threshold_mm", kFailureMm},
          {"scored_frames", d.scored_frames},
          {"failed_frames", d.failed},
          {"failed_recovery_tried", d.failed_tried},
          {"failed_recovery_not_tried", d.failed_missed}};
}

}  // namespace handtrack::eval
