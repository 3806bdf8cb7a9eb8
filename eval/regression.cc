#include "eval/regression.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

namespace handtrack::eval {
namespace {

constexpr const char* kRegenerate = "regenerate it with --update";

// A field of the reference; nullopt when it is missing or of another type (the caller
// says which, as a failure: a hand-edited or old reference must not crash the check).
std::optional<double> NumberAt(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_number()) return std::nullopt;
  return j.at(key).get<double>();
}

std::optional<std::string> StringAt(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j.at(key).is_string()) return std::nullopt;
  return j.at(key).get<std::string>();
}

class CheckLog {
 public:
  void Ok(std::string line) { check_.lines.push_back(std::move(line) + "  ok"); }
  void Fail(std::string line) {
    check_.passed = false;
    check_.failures.push_back(line);
    check_.lines.push_back(std::move(line));
  }
  RegressionCheck Take() { return std::move(check_); }

 private:
  RegressionCheck check_;
};

// One sequence in both the run and the reference: the frame count, then the mean error.
void CompareSequence(const SequenceRun& s, const nlohmann::json& ref, bool ref_has_frames,
                     const RegressionLimits& limits, CheckLog& log) {
  const int frames = static_cast<int>(s.frames.size());
  if (ref_has_frames) {
    const int ref_frames = static_cast<int>(*NumberAt(ref, "frames"));
    if (frames != ref_frames) {
      // The errors are over other frames then: comparing them would name the wrong cause.
      log.Fail(fmt::format("{}: frame count {} differs from the reference's {}", s.name, frames,
                           ref_frames));
      return;
    }
  }
  const std::optional<double> ref_mm = NumberAt(ref, "mean_error_mm");
  if (!ref_mm) {
    log.Fail(fmt::format("{}: reference has no mean_error_mm: {}", s.name, kRegenerate));
    return;
  }
  const double now_mm = s.score.mean_error_mm;
  const double change_mm = now_mm - *ref_mm;
  const std::string line = fmt::format(
      "{:<12} mean error {:6.2f} mm, reference {:6.2f} mm, change {:+.2f} mm (limit {:.2f} mm "
      "either way), {} frames",
      s.name, now_mm, *ref_mm, change_mm, limits.error_abs_mm, frames);
  if (std::abs(change_mm) <= limits.error_abs_mm) {
    log.Ok(line);
  } else if (change_mm > 0) {
    log.Fail(line + "  ROSE: mean error rose beyond the limit");
  } else if (change_mm < 0) {
    log.Fail(line +
             "  FELL: mean error fell beyond the limit; if the improvement is meant, update the "
             "reference deliberately");
  } else {
    log.Fail(line + "  NOT FINITE: mean error is not a number");
  }
}

}  // namespace

nlohmann::json RegressionReference(const EvalRun& run, int frames_per_sequence) {
  if (run.methods.empty())
    throw std::invalid_argument("RegressionReference: the run has no method");
  const MethodRun& m = run.methods.front();
  nlohmann::json seqs = nlohmann::json::object();
  for (const SequenceRun& s : m.sequences) {
    seqs[s.name] = {{"frames", s.frames.size()}, {"mean_error_mm", s.score.mean_error_mm}};
  }
  return {{"method", m.name},
          {"git", run.git},
          {"dataset", run.dataset},
          {"dataset_hash", run.dataset_hash},
          {"frames_per_sequence", frames_per_sequence},
          {"frame_ms_median", m.overall.frame_ms_median},
          {"sequences", seqs}};
}

RegressionCheck CompareWithReference(const EvalRun& run, int frames_per_sequence,
                                     const nlohmann::json& reference,
                                     const RegressionLimits& limits) {
  if (run.methods.empty())
    throw std::invalid_argument("CompareWithReference: the run has no method");
  const MethodRun& m = run.methods.front();
  CheckLog log;
  if (!reference.is_object() || !reference.contains("sequences") ||
      !reference.at("sequences").is_object()) {
    log.Fail(fmt::format("reference has no \"sequences\" object: {}", kRegenerate));
    return log.Take();
  }
  const nlohmann::json& ref_seqs = reference.at("sequences");

  // What was run, and on what: a difference here makes the figures incomparable.
  const std::optional<std::string> ref_method = StringAt(reference, "method");
  if (ref_method != m.name) {
    log.Fail(fmt::format("method '{}' differs from the reference's '{}'", m.name,
                         ref_method.value_or("(none)")));
  }
  const std::optional<std::string> ref_hash = StringAt(reference, "dataset_hash");
  if (!ref_hash) {
    log.Fail(fmt::format("reference has no dataset_hash: {}", kRegenerate));
  } else if (*ref_hash != run.dataset_hash) {
    log.Fail(fmt::format(
        "dataset hash {} differs from the reference's {}: not the data the reference was made "
        "on (regenerate the data, or deliberately the reference)",
        run.dataset_hash, *ref_hash));
  } else {
    log.Ok(fmt::format("dataset hash {} as in the reference", run.dataset_hash));
  }
  const std::optional<double> ref_fps = NumberAt(reference, "frames_per_sequence");
  if (!ref_fps) {
    log.Fail(fmt::format("reference has no frames_per_sequence: {}", kRegenerate));
  } else if (*ref_fps != frames_per_sequence) {
    log.Fail(fmt::format("frames per sequence: --frames {} differs from the reference's {}",
                         frames_per_sequence, *ref_fps));
  }
  bool ref_has_frames = true;
  for (const auto& [name, ref] : ref_seqs.items())
    ref_has_frames &= NumberAt(ref, "frames").has_value();
  if (!ref_has_frames) {
    log.Fail(fmt::format(
        "reference has no per-sequence frame counts (written before they were recorded): {}",
        kRegenerate));
  }

  std::set<std::string> run_names;
  for (const SequenceRun& s : m.sequences) {
    run_names.insert(s.name);
    if (!ref_seqs.contains(s.name)) {
      log.Fail(fmt::format("{}: extra sequence in the run, not in the reference", s.name));
      continue;
    }
    CompareSequence(s, ref_seqs.at(s.name), ref_has_frames, limits, log);
  }
  for (const auto& [name, ref] : ref_seqs.items()) {
    if (!run_names.count(name))
      log.Fail(fmt::format("{}: sequence of the reference missing from the run", name));
  }

  const std::optional<double> ref_ms = NumberAt(reference, "frame_ms_median");
  if (!ref_ms) {
    log.Fail(fmt::format("reference has no frame_ms_median: {}", kRegenerate));
  } else {
    const double now_ms = m.overall.frame_ms_median;
    const std::string line =
        fmt::format("frame time median {:.2f} ms, reference {:.2f} ms, limit {:.2f} ms", now_ms,
                    *ref_ms, limits.frame_time_ratio * *ref_ms);
    if (now_ms > limits.frame_time_ratio * *ref_ms) {
      log.Fail(line + "  REGRESSED");
    } else {
      log.Ok(line);
    }
  }
  return log.Take();
}

}  // namespace handtrack::eval
