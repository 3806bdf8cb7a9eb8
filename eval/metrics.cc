#include "eval/metrics.h"

#include <algorithm>
#include <numeric>

namespace handtrack::eval {

std::optional<double> FrameFingertipError(const Fingertips& estimate,
                                          const datasets::LabelFrame& truth) {
  double sum = 0;
  int n = 0;
  for (int i = 0; i < 5; ++i) {
    if (!truth.valid[i]) continue;
    sum += (estimate[i] - truth.point_mm[i]).norm();
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

double Percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const double pos = fraction * static_cast<double>(values.size() - 1);
  const size_t lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

double Median(std::vector<double> values) { return Percentile(std::move(values), 0.5); }

SequenceScore ScoreSequence(const std::vector<std::optional<double>>& frame_errors,
                            const std::vector<double>& frame_ms) {
  SequenceScore s;
  s.frames = static_cast<int>(frame_errors.size());
  double sum = 0;
  std::array<int, 4> below{};
  for (const auto& e : frame_errors) {
    if (!e) continue;
    ++s.valid_frames;
    sum += *e;
    for (size_t k = 0; k < kErrorThresholdsMm.size(); ++k) below[k] += *e < kErrorThresholdsMm[k];
  }
  if (s.valid_frames > 0) {
    s.mean_error_mm = sum / s.valid_frames;
    for (size_t k = 0; k < below.size(); ++k) s.pct_below[k] = 100.0 * below[k] / s.valid_frames;
  }
  s.frame_ms_median = Median(frame_ms);
  s.frame_ms_p95 = Percentile(frame_ms, 0.95);
  return s;
}

OverallScore ScoreOverall(const std::vector<SequenceScore>& sequences,
                          const std::vector<std::vector<std::optional<double>>>& frame_errors,
                          const std::vector<double>& all_frame_ms) {
  OverallScore o;
  int counted = 0;
  for (const SequenceScore& s : sequences) {
    if (s.valid_frames == 0) continue;
    o.mean_error_mm += s.mean_error_mm;
    ++counted;
  }
  if (counted > 0) o.mean_error_mm /= counted;
  double sum = 0;
  int n = 0;
  for (const auto& seq : frame_errors) {
    for (const auto& e : seq) {
      if (e) sum += *e, ++n;
    }
  }
  o.mean_error_mm_all_frames = n > 0 ? sum / n : 0;
  o.frame_ms_median = Median(all_frame_ms);
  return o;
}

}  // namespace handtrack::eval
