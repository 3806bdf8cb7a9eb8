#include "eval/failure_detection.h"

namespace handtrack::eval {

FailureDetection ScoreFailureDetection(std::span<const SequenceRun> sequences) {
  FailureDetection d;
  for (const SequenceRun& s : sequences) {
    for (size_t f = 0; f < s.errors_mm.size() && f < s.frames.size(); ++f) {
      if (!s.errors_mm[f]) continue;
      ++d.scored_frames;
      if (!(*s.errors_mm[f] > kFailureMm)) continue;
      ++d.failed;
      (s.frames[f].recovery_tried ? d.failed_tried : d.failed_missed) += 1;
      if (f >= s.failure_kinds.size()) continue;  // not classified: in no kind
      const int kind = static_cast<int>(s.failure_kinds[f]);
      ++d.kinds[kind];
      d.kinds_mean_error_mm[kind] += *s.errors_mm[f];
    }
  }
  for (double& e : d.kinds_mean_error_mm) e = d.scored_frames > 0 ? e / d.scored_frames : 0;
  return d;
}

nlohmann::json FailureDetectionJson(const FailureDetection& d) {
  nlohmann::json kinds = nlohmann::json::object();
  for (const FailureKind k : kFailedKinds) {
    const int i = static_cast<int>(k);
    kinds[std::string(FailureKindName(k))] = {{"frames", d.kinds[i]},
                                              {"mean_error_part_mm", d.kinds_mean_error_mm[i]}};
  }
  return {{"threshold_mm", kFailureMm},
          {"scored_frames", d.scored_frames},
          {"failed_frames", d.failed},
          {"failed_recovery_tried", d.failed_tried},
          {"failed_recovery_not_tried", d.failed_missed},
          {"failed_kinds", kinds}};
}

}  // namespace handtrack::eval
