#include "eval/regression.h"

#include <fmt/format.h>

#include <algorithm>

namespace handtrack::eval {

nlohmann::json RegressionReference(const EvalRun& run, int frames_per_sequence) {
  const MethodRun& m = run.methods.front();
  nlohmann::json seqs = nlohmann::json::object();
  for (const SequenceRun& s : m.sequences)
    seqs[s.name] = {{"mean_error_mm", s.score.mean_error_mm}};
  return {{"method", m.name},
          {"git", run.git},
          {"dataset", run.dataset},
          {"dataset_hash", run.dataset_hash},
          {"frames_per_sequence", frames_per_sequence},
          {"frame_ms_median", m.overall.frame_ms_median},
          {"sequences", seqs}};
}

RegressionCheck CompareWithReference(const EvalRun& run, const nlohmann::json& reference,
                                     const RegressionLimits& limits) {
  RegressionCheck check;
  const MethodRun& m = run.methods.front();
  auto fail = [&](std::string line) {
    check.passed = false;
    check.failures.push_back(line);
    check.lines.push_back(std::move(line));
  };
  const nlohmann::json& ref_seqs = reference.at("sequences");
  for (const SequenceRun& s : m.sequences) {
    if (!ref_seqs.contains(s.name)) {
      fail(fmt::format("{}: no reference figure", s.name));
      continue;
    }
    const double ref = ref_seqs.at(s.name).at("mean_error_mm").get<double>();
    const double limit = ref + std::max(limits.error_abs_mm, limits.error_rel * ref);
    const double now = s.score.mean_error_mm;
    const std::string line =
        fmt::format("{:<12} mean error {:6.2f} mm, reference {:6.2f} mm, limit {:6.2f} mm", s.name,
                    now, ref, limit);
    if (now > limit) {
      fail(line + "  REGRESSED");
    } else {
      check.lines.push_back(line + "  ok");
    }
  }
  const double ref_ms = reference.at("frame_ms_median").get<double>();
  const double now_ms = m.overall.frame_ms_median;
  const std::string line =
      fmt::format("frame time median {:.2f} ms, reference {:.2f} ms, limit {:.2f} ms", now_ms,
                  ref_ms, limits.frame_time_ratio * ref_ms);
  if (now_ms > limits.frame_time_ratio * ref_ms) {
    fail(line + "  REGRESSED");
  } else {
    check.lines.push_back(line + "  ok");
  }
  return check;
}

}  // namespace handtrack::eval
