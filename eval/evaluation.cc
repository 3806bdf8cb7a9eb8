#include "eval/evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "datasets/depth_files.h"
#include "datasets/depth_sequence.h"
#include "datasets/hand_labels.h"
#include "eval/frame_stream.h"
#include "eval/hand_scores.h"
#include "eval/parallel.h"
#include "eval/progress_line.h"
#include "eval/provenance.h"

namespace handtrack::eval {
namespace {

// The sequences being evaluated, for the threads that help decode their frames.
class OpenStreams {
 public:
  void Add(std::shared_ptr<FrameStream> stream) {
    std::lock_guard lock(mutex_);
    streams_.push_back(std::move(stream));
  }
  void Remove(const FrameStream* stream) {
    std::lock_guard lock(mutex_);
    std::erase_if(streams_, [&](const auto& s) { return s.get() == stream; });
  }
  // Decodes a frame ahead in the first sequence that has one to decode.
  bool DecodeAhead() {
    std::vector<std::shared_ptr<FrameStream>> streams;
    {
      std::lock_guard lock(mutex_);
      streams = streams_;
    }
    for (const auto& s : streams) {
      if (s->DecodeAhead()) return true;
    }
    return false;
  }

 private:
  std::mutex mutex_;
  // Shared: a helper may still hold a stream whose sequence has ended with an error.
  std::vector<std::shared_ptr<FrameStream>> streams_;
};

// The given methods on one sequence, a frame at a time (each frame is decoded once), then
// each method's frames scored against the labels. The methods get the camera and the
// frames only (SequenceInput); the labels stay here, for Score.
std::vector<SequenceRun> RunSequence(const std::vector<const Method*>& methods, FrameStream& stream,
                                     bool score, ProgressLine& progress) {
  const datasets::Sequence& seq = stream.sequence();
  const std::string label =
      methods.size() == 1 ? methods[0]->name : fmt::format("{} methods", methods.size());
  const SequenceInput input{seq.name, seq.camera, stream.size()};
  std::vector<std::unique_ptr<SequenceRunner>> runners;
  for (const Method* m : methods) runners.push_back(m->start(input));
  std::vector<SequenceRun> runs(methods.size());
  const int n = static_cast<int>(stream.size());
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    const DepthImage depth = stream.Next();
    // The order rotates frame by frame: the first method to see a frame pays for bringing
    // it into the cache (on synthdev about 0.015 ms a frame, 3% of a median frame), so a
    // fixed order made the first row of a report or sweep look slower.
    for (size_t j = 0; j < methods.size(); ++j) {
      const size_t k = (j + static_cast<size_t>(i)) % methods.size();
      runs[k].frames.push_back(runners[k]->Step(depth));
    }
    progress.Frame(label, seq.name, start, i, n);
  }
  for (size_t k = 0; k < methods.size(); ++k) {
    runs[k].name = seq.name;
    runs[k].info = runners[k]->Info();
    if (score) ScoreSequenceRun(seq.hands, seq.labels, seq.hands_overlap_px, runs[k]);
  }
  return runs;
}

// Method k's run of `sequence` that an earlier run finished, if there is one.
const FinishedRun* FinishedRunOf(const EvalOptions& options, size_t k,
                                 const std::string& sequence) {
  if (k >= options.finished.size()) return nullptr;
  const auto it = options.finished[k].find(sequence);
  return it == options.finished[k].end() ? nullptr : &it->second;
}

// An eval needs labels: a dataset without them stops here, before any work, with a
// message that points to `handtrack track` (the same frames, run without a score).
void CheckLabelled(const std::filesystem::path& root, const std::vector<std::string>& names) {
  const std::string track = fmt::format(
      "to run the tracker on a recording without labels, use handtrack track --data {} --out DIR",
      root.string());
  if (names.empty()) {
    if (datasets::HasDepthPngs(root)) {
      throw datasets::DataError(fmt::format(
          "{}: a plain folder of depth frames, with no labels to score against (eval needs "
          "<seq>/tof/depth and <seq>/annotations/Pos3D.txt); {}",
          root.string(), track));
    }
    throw datasets::DataError(
        fmt::format("{}: no sequence folders (<seq>/tof/depth) found", root.string()));
  }
  for (const std::string& name : names) {
    const std::filesystem::path dir = root / name, labels = dir / "annotations" / "Pos3D.txt";
    std::error_code ec;
    // A missing sequence folder is the reader's error; only missing labels are ours (of
    // either layout: datasets/hand_labels.h).
    if (std::filesystem::is_directory(dir / "tof" / "depth", ec) &&
        !datasets::HasHandLabelFiles(dir)) {
      throw datasets::DataError(fmt::format(
          "sequence {}: no labels ({} does not exist), so there is nothing to score; {}", name,
          labels.string(), track));
    }
  }
}

}  // namespace

EvalRun RunEvaluation(const EvalOptions& options, const std::vector<Method>& methods) {
  EvalRun run;
  run.dataset = std::filesystem::absolute(options.data_dir).lexically_normal().filename().string();
  if (run.dataset.empty()) run.dataset = options.data_dir.parent_path().filename().string();
  run.dataset_info = DatasetInfo(options.data_dir);
  run.git = GitRevision(options.source_dir);
  std::optional<datasets::Recording> recording;
  if (options.depth_only) recording = datasets::FindRecording(options.data_dir);
  const std::vector<std::string> names = !options.sequences.empty() ? options.sequences
                                         : recording                ? recording->sequences
                                                     : datasets::ListSequences(options.data_dir);
  if (!recording) CheckLabelled(options.data_dir, names);
  for (const Method& m : methods) run.methods.push_back({m.name, m.description, m.config, {}, {}});

  // Jobs: each sequence with a group of the methods still to run on it (all but those
  // with a finished run), read, run and scored on its own, in parallel; results are
  // gathered in the order of `names`. Each group decodes the frames once, so the methods
  // are split only when there are fewer sequences to run than threads. The dataset's
  // hash is one more job, the last: it fills the time that a thread would otherwise wait
  // for the last sequence, as does decoding frames ahead for the sequences still running.
  const int sequences = static_cast<int>(names.size());
  const int methods_n = static_cast<int>(methods.size());
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto groups_for = [&](int sequences_to_run, int methods_to_run) {
    return std::clamp((threads + sequences_to_run - 1) / std::max(1, sequences_to_run), 1,
                      std::max(1, methods_to_run));
  };
  // As an uninterrupted run: the threads are part of the record (summary.json).
  run.threads = std::min(threads, sequences * groups_for(sequences, methods_n));
  std::vector<std::vector<SequenceRun>> per_sequence(names.size(),
                                                     std::vector<SequenceRun>(methods.size()));
  std::vector<SequenceInfo> infos(names.size());
  // What an earlier run finished is taken as it is; the rest is to run.
  std::vector<std::vector<int>> to_run(names.size());
  for (int s = 0; s < sequences; ++s) {
    for (int k = 0; k < methods_n; ++k) {
      if (const FinishedRun* done = FinishedRunOf(options, k, names[s])) {
        per_sequence[s][k] = done->run;
        infos[s] = done->sequence;  // replaced by the sequence as read if it runs
      } else {
        to_run[s].push_back(k);
      }
    }
  }
  struct Job {
    int sequence;
    std::vector<int> methods;
    bool first;  // the sequence's first group: it records the SequenceInfo
  };
  std::vector<Job> jobs;
  const int sequences_to_run = static_cast<int>(
      std::count_if(to_run.begin(), to_run.end(), [](const auto& m) { return !m.empty(); }));
  for (int s = 0; s < sequences; ++s) {
    const int n = static_cast<int>(to_run[s].size());
    const int groups = groups_for(sequences_to_run, n);
    for (int g = 0; g < groups && n > 0; ++g) {
      jobs.push_back({s,
                      std::vector<int>(to_run[s].begin() + g * n / groups,
                                       to_run[s].begin() + (g + 1) * n / groups),
                      g == 0});
    }
  }
  const bool hash_job = options.dataset_hash.empty();
  if (!hash_job) run.dataset_hash = options.dataset_hash;
  ProgressLine progress(options.progress, /*in_place=*/run.threads == 1);
  OpenStreams open;
  RunParallel(
      static_cast<int>(jobs.size()) + hash_job, run.threads,
      [&](int j) {
        if (j == static_cast<int>(jobs.size())) {
          run.dataset_hash = DatasetHash(
              options.data_dir,
              recording && recording->layout == datasets::RecordingLayout::kPlainFolder);
          return;
        }
        const Job& job = jobs[j];
        const int s = job.sequence;
        auto stream = std::make_shared<FrameStream>(
            recording ? datasets::ReadDepthSequence(*recording, names[s], options.read)
                      : datasets::ReadSequence(options.data_dir, names[s], options.read));
        const datasets::Sequence& seq = stream->sequence();
        SequenceInfo info;
        info.name = seq.name, info.axis_check = seq.axis_check, info.warnings = seq.warnings;
        info.label_frames = static_cast<int>(seq.labels.size());
        for (const datasets::HandLabels& h : seq.hands) info.labelled_sides.push_back(h.side);
        info.hands_overlap_px = seq.hands_overlap_px;
        if (job.first) {
          infos[s] = info;
          for (const std::string& w : seq.warnings) progress.Print(fmt::format("warning: {}\n", w));
        }
        std::vector<const Method*> group;
        for (int k : job.methods) group.push_back(&methods[k]);
        open.Add(stream);
        try {
          std::vector<SequenceRun> runs =
              RunSequence(group, *stream, /*score=*/!recording, progress);
          for (size_t i = 0; i < runs.size(); ++i) {
            if (options.on_finished) options.on_finished(job.methods[i], info, runs[i]);
            per_sequence[s][job.methods[i]] = std::move(runs[i]);
          }
        } catch (...) {
          open.Remove(stream.get());
          throw;
        }
        open.Remove(stream.get());
      },
      [&] { return open.DecodeAhead(); });
  run.sequences = std::move(infos);
  for (size_t s = 0; s < names.size(); ++s) {
    for (size_t k = 0; k < methods.size(); ++k)
      run.methods[k].sequences.push_back(std::move(per_sequence[s][k]));
  }
  for (MethodRun& m : run.methods) {
    if (recording) break;  // nothing to score
    ScoreMethodRun(m);
  }
  if (!recording) {
    for (const std::string& w : SideWarnings(run.sequences, run.methods)) {
      progress.Print(fmt::format("warning: {}\n", w));
      run.warnings.push_back(w);
    }
  }
  return run;
}

void ScoreSequenceRun(const std::vector<datasets::LabelFrame>& labels, SequenceRun& sr) {
  if (labels.size() < sr.frames.size()) {
    throw std::invalid_argument(fmt::format("sequence {}: {} frames to score but {} labels",
                                            sr.name, sr.frames.size(), labels.size()));
  }
  sr.errors_mm.clear(), sr.tip_errors_mm.clear(), sr.failure_kinds.clear();
  for (size_t f = 0; f < sr.frames.size(); ++f) {
    sr.errors_mm.push_back(FrameFingertipError(sr.frames[f].tips_in_camera, labels[f]));
    sr.failure_kinds.push_back(ClassifyFailure(sr.frames[f].tips_in_camera, labels[f]));
    std::array<std::optional<double>, 5> tips;
    for (int i = 0; i < 5; ++i) {
      if (labels[f].valid[i])
        tips[i] = (sr.frames[f].tips_in_camera[i] - labels[f].point_mm[i]).norm();
    }
    sr.tip_errors_mm.push_back(tips);
  }
  ScoreFromErrors(sr);
}

void ScoreSequenceRun(const std::vector<datasets::HandLabels>& hands,
                      const std::vector<datasets::LabelFrame>& primary,
                      const std::vector<int>& hands_overlap_px, SequenceRun& sr) {
  // Per frame the labels of the frame's own hand: of its side when that side is labelled.
  std::vector<datasets::LabelFrame> labels = primary;
  for (size_t f = 0; f < std::min(labels.size(), sr.frames.size()); ++f) {
    const std::optional<HandSide> side = sr.frames[f].side;
    for (const datasets::HandLabels& h : hands) {
      if (side && h.side == *side && f < h.frames.size()) labels[f] = h.frames[f];
    }
  }
  ScoreSequenceRun(labels, sr);
  if (hands.size() == 2) ScoreHands(hands, hands_overlap_px, sr);
}

void ScoreFromErrors(SequenceRun& sr) {
  std::vector<double> frame_ms;
  for (const MethodFrame& f : sr.frames) frame_ms.push_back(f.frame_ms());
  sr.score = ScoreSequence(sr.errors_mm, frame_ms);
}

void ScoreMethodRun(MethodRun& m) {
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

}  // namespace handtrack::eval
