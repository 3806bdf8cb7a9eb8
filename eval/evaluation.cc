#include "eval/evaluation.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <algorithm>
#include <cstdio>
#include <mutex>
#include <thread>

#include "eval/parallel.h"
#include "eval/provenance.h"

namespace handtrack::eval {
namespace {

// A progress line on stderr: rewritten in place on a terminal when one sequence runs at
// a time; otherwise one line per finished sequence, so that logs stay short and parallel
// sequences do not overwrite each other.
class ProgressLine {
 public:
  ProgressLine(bool enabled, bool in_place)
      : enabled_(enabled), in_place_(in_place && isatty(fileno(stderr))) {}

  void Frame(const std::string& method, const std::string& sequence,
             std::chrono::steady_clock::time_point start, int i, int n) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const bool done = i + 1 == n;
    std::lock_guard lock(mutex_);
    if (!done && (!in_place_ || now - last_ < std::chrono::milliseconds(200))) return;
    last_ = now;
    const double s = std::chrono::duration<double>(now - start).count();
    fmt::print(stderr, "{}[{}] {:<12} frame {:4d}/{:<4d} {:7.1f} fps{}", in_place_ ? "\r" : "",
               method, sequence, i + 1, n, s > 0 ? (i + 1) / s : 0.0, done ? "\n" : "");
    std::fflush(stderr);
  }
  void Print(const std::string& text) {
    std::lock_guard lock(mutex_);
    fmt::print(stderr, "{}", text);
  }

 private:
  bool enabled_, in_place_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_;
};

// One method on one sequence, scored against its labels.
SequenceRun RunSequence(const Method& method, const datasets::Sequence& seq,
                        ProgressLine& progress) {
  const auto start = std::chrono::steady_clock::now();
  SequenceRun sr;
  sr.name = seq.name;
  MethodOutput output = method.run(seq, [&](int i, int n) {
    progress.Frame(method.name, seq.name, start, i, n);
  });
  sr.frames = std::move(output.frames);
  sr.info = std::move(output.info);
  if (sr.frames.size() != seq.labels.size()) {
    throw std::logic_error(fmt::format("method {} returned {} frames for {} ({} expected)",
                                       method.name, sr.frames.size(), seq.name,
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
  return sr;
}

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
  for (const Method& m : methods) run.methods.push_back({m.name, m.config, {}, {}});

  // Each sequence is read, run and scored on its own, in parallel; results are gathered
  // in the order of `names`. The dataset's hash is one more job, the last: it fills the
  // time that a thread would otherwise wait for the last sequence.
  const int threads = std::min<int>(static_cast<int>(names.size()),
                                    options.threads > 0 ? options.threads
                                                        : std::max(1u, std::thread::hardware_concurrency()));
  run.threads = threads;
  ProgressLine progress(options.progress, /*in_place=*/threads == 1);
  std::vector<SequenceInfo> infos(names.size());
  std::vector<std::vector<SequenceRun>> per_sequence(names.size());
  RunParallel(static_cast<int>(names.size()) + 1, threads, [&](int s) {
    if (s == static_cast<int>(names.size())) {
      run.dataset_hash = DatasetHash(options.data_dir);
      return;
    }
    const std::string& name = names[s];
    const datasets::Sequence seq = datasets::ReadSequence(options.data_dir, name, options.read);
    infos[s] = {name, seq.axis_check, seq.warnings};
    for (const std::string& w : seq.warnings) progress.Print(fmt::format("warning: {}\n", w));
    for (const Method& method : methods) {
      per_sequence[s].push_back(RunSequence(method, seq, progress));
    }
  });
  run.sequences = std::move(infos);
  for (size_t s = 0; s < names.size(); ++s) {
    for (size_t k = 0; k < methods.size(); ++k)
      run.methods[k].sequences.push_back(std::move(per_sequence[s][k]));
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
