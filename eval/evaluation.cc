#include "eval/evaluation.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "eval/provenance.h"

namespace handtrack::eval {
namespace {

// A progress line on stderr: rewritten in place on a terminal, otherwise one line per
// sequence so that logs stay short.
class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled), tty_(isatty(fileno(stderr))) {}

  void Start(const std::string& method, const std::string& sequence) {
    method_ = method, sequence_ = sequence;
    start_ = last_ = std::chrono::steady_clock::now();
  }
  void Frame(int i, int n) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const bool done = i + 1 == n;
    if (!done && (!tty_ || now - last_ < std::chrono::milliseconds(200))) return;
    last_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    fmt::print(stderr, "{}[{}] {:<12} frame {:4d}/{:<4d} {:7.1f} fps{}", tty_ ? "\r" : "", method_,
               sequence_, i + 1, n, s > 0 ? (i + 1) / s : 0.0, done ? "\n" : "");
    std::fflush(stderr);
  }

 private:
  bool enabled_, tty_;
  std::string method_, sequence_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace

EvalRun RunEvaluation(const EvalOptions& options, const std::vector<Method>& methods) {
  EvalRun run;
  run.dataset = std::filesystem::absolute(options.data_dir).lexically_normal().filename().string();
  if (run.dataset.empty()) run.dataset = options.data_dir.parent_path().filename().string();
  run.git = GitRevision(options.source_dir);
  const std::vector<std::string> names =
      options.sequences.empty() ? datasets::ListSequences(options.data_dir) : options.sequences;
  if (names.empty()) {
    throw datasets::DataError(
        fmt::format("{}: no sequence folders (<seq>/tof/depth) found", options.data_dir.string()));
  }
  run.dataset_hash = DatasetHash(options.data_dir);
  for (const Method& m : methods) run.methods.push_back({m.name, m.config, {}, {}});

  ProgressLine progress(options.progress);
  for (const std::string& name : names) {
    const datasets::Sequence seq = datasets::ReadSequence(options.data_dir, name, options.read);
    run.sequences.push_back({name, seq.axis_check, seq.warnings});
    for (const std::string& w : seq.warnings) fmt::print(stderr, "warning: {}\n", w);
    for (size_t k = 0; k < methods.size(); ++k) {
      progress.Start(methods[k].name, name);
      SequenceRun sr;
      sr.name = name;
      MethodOutput output = methods[k].run(seq, [&](int i, int n) { progress.Frame(i, n); });
      sr.frames = std::move(output.frames);
      sr.info = std::move(output.info);
      if (sr.frames.size() != seq.labels.size()) {
        throw std::logic_error(fmt::format("method {} returned {} frames for {} ({} expected)",
                                           methods[k].name, sr.frames.size(), name,
                                           seq.labels.size()));
      }
      std::vector<double> frame_ms;
      for (size_t f = 0; f < sr.frames.size(); ++f) {
        sr.errors_mm.push_back(FrameFingertipError(sr.frames[f].tips_in_camera, seq.labels[f]));
        std::array<std::optional<double>, 5> tips;
        for (int i = 0; i < 5; ++i) {
          if (seq.labels[f].valid[i]) {
            tips[i] = (sr.frames[f].tips_in_camera[i] - seq.labels[f].point_mm[i]).norm();
          }
        }
        sr.tip_errors_mm.push_back(tips);
        frame_ms.push_back(sr.frames[f].frame_ms());
      }
      sr.score = ScoreSequence(sr.errors_mm, frame_ms);
      run.methods[k].sequences.push_back(std::move(sr));
    }
  }
  for (MethodRun& m : run.methods) {
    std::vector<SequenceScore> scores;
    std::vector<std::vector<std::optional<double>>> errors;
    std::vector<double> all_ms;
    for (const SequenceRun& s : m.sequences) {
      scores.push_back(s.score);
      errors.push_back(s.errors_mm);
      for (const MethodFrame& f : s.frames) all_ms.push_back(f.frame_ms());
    }
    m.overall = ScoreOverall(scores, errors, all_ms);
  }
  return run;
}

}  // namespace handtrack::eval
