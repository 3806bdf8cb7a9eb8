#include "eval/track_outputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "datasets/depth_sequence.h"
#include "datasets/file_io.h"
#include "eval/alarms_report.h"
#include "eval/metrics.h"
#include "eval/pictures.h"
#include "eval/user_model_report.h"
#include "eval/write_predictions.h"
#include "tracker/silhouette.h"
#include "tracker/user_model_fit.h"

namespace handtrack::eval {
namespace fs = std::filesystem;
namespace {

// The file's folder is made first (predictions/<method>/, poses/<method>/).
void WriteInNewFolder(const fs::path& file, const std::string& bytes) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  datasets::WriteFileAtomically(file, bytes);
}

void WritePoses(const SequenceRun& s, const fs::path& file) {
  std::ostringstream out;
  // Columns: frame (0-based); scale_length, scale_width, scale_depth, scale_sigma,
  // scale_fingers (the user model's scales, tracker/user_model_fit.h, 1 = the default
  // hand); then the 26
  // pose parameters of tracker/hand_pose.h in its order (wrist translation in mm in the
  // camera frame, rotations and joint angles in rad). Empty cells: the method has no pose.
  out << "frame,scale_length,scale_width,scale_depth,scale_sigma,scale_fingers";
  for (int i = 0; i < kNumPoseParams; ++i) out << "," << PoseParamName(i);
  out << "\n";
  for (size_t f = 0; f < s.frames.size(); ++f) {
    out << f;
    if (const auto& m = s.frames[f].model) {
      out << fmt::format(",{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}", m->scales.length, m->scales.width,
                         m->scales.depth, m->scales.sigma, m->scales.fingers);
      for (int i = 0; i < kNumPoseParams; ++i) out << fmt::format(",{:.6g}", m->theta[i]);
    } else {
      out << std::string(5 + kNumPoseParams, ',');
    }
    out << "\n";
  }
  WriteInNewFolder(file, out.str());
}

void WriteDiagnostics(const MethodRun& m, const fs::path& file) {
  std::ostringstream out;
  // Columns: sequence; frame (0-based); lost (1: no hand in range, the pose was held);
  // recovery_tried (1: the method suspected a failure and tried to restart);
  // reinitialised (1: ... and did); silhouette_iou (the method's model against its data,
  // empty when lost); mask_iou (the model against the hand mask, empty without masks);
  // visible_mask_iou (the same outside the held object, empty without object masks);
  // iterations (of the method's optimiser, empty when lost or it has none); preprocess_ms,
  // optimize_ms, frame_ms (wall time); alarms (the failure triggers that fired, "+"-joined,
  // empty when none: tracker/failure_detector.h).
  out << "sequence,frame,lost,recovery_tried,reinitialised,silhouette_iou,mask_iou,"
         "visible_mask_iou,iterations,preprocess_ms,optimize_ms,frame_ms,alarms\n";
  const auto cell = [](const std::optional<double>& v) {
    return v ? fmt::format("{:.4f}", *v) : std::string();
  };
  const auto at = [](const std::vector<std::optional<double>>& v, size_t f) {
    return f < v.size() ? v[f] : std::nullopt;
  };
  for (const SequenceRun& s : m.sequences) {
    for (size_t f = 0; f < s.frames.size(); ++f) {
      const MethodFrame& x = s.frames[f];
      out << fmt::format("{},{},{},{},{},{},{},{},{},{:.4f},{:.4f},{:.4f},{}\n", s.name, f,
                         x.lost ? 1 : 0, x.recovery_tried ? 1 : 0, x.reinitialised ? 1 : 0,
                         cell(x.silhouette_iou), cell(at(s.mask_iou, f)),
                         cell(at(s.visible_mask_iou, f)),
                         x.iterations ? std::to_string(*x.iterations) : "", x.preprocess_ms,
                         x.optimize_ms, x.frame_ms(), x.alarms);
    }
  }
  WriteInNewFolder(file, out.str());
}

void WriteReport(const EvalRun& run, const fs::path& file) {
  const MethodRun& m = run.methods.front();
  std::ostringstream out;
  out << "# Tracking without labels\n\n";
  out << fmt::format("Recording `{}` ({}), method `{}`, code `{}`.\n\n", run.dataset,
                     run.dataset_hash, m.name, run.git);
  out << fmt::format(
      "No labels, so no fingertip error: what the run says of itself. Lost: no hand in the "
      "depth range (the pose is held). Recovery tried: the tracker suspected a failure and "
      "tried rest-pose hypotheses; re-initialised: one of them won. Silhouette IoU: the "
      "model's projected silhouette against the data's (its range- and forearm-cut depth, "
      "which includes whatever the hand holds), median over the frames not lost; IoU >= {} "
      "is the share of all frames. Mask IoU: the silhouette of the model's hand (without its "
      "forearm Gaussians, hand_model.h's HandOnly) against the sequence's hand mask "
      "(`tof/mask/`, the hand alone, without the object or the forearm; - without masks), the "
      "same way. Visible mask IoU: the same over the pixels that do not show the held object "
      "(`tof/object/`; - without object masks): the mask is the visible hand, and a model right "
      "about the hand behind the object is not wrong there. Tip motion: fingertip jitter, the "
      "median over frames and fingers of a tip's "
      "motion from the frame before. Frame time: preprocessing and optimisation, one core per "
      "sequence ({} thread(s)).\n\n",
      kGoodIoU, run.threads);
  out << fmt::format(
      "| sequence | frames | lost | recovery tried | re-initialised | IoU median | IoU >= {0} | "
      "mask IoU median | mask IoU >= {0} | visible mask IoU median | visible mask IoU >= {0} | "
      "tip motion mm (median) | frame ms (median) | frame ms (p95) |\n",
      kGoodIoU);
  out << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const auto cells = [](const std::optional<IoUSummary>& iou) {
    return iou ? fmt::format("{:.3f} | {:.1f}%", iou->median, 100 * iou->good_fraction)
               : std::string("- | -");
  };
  for (const SequenceRun& s : m.sequences) {
    const TrackSummary t = SummariseTrack(s);
    out << fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {:.2f} | {:.2f} | {:.2f} |\n",
                       s.name, t.frames, t.lost_frames, t.recovery_tried_frames,
                       t.reinitialised_frames, cells(t.iou), cells(t.mask_iou),
                       cells(t.visible_mask_iou), t.tip_motion_mm_median, t.frame_ms_median,
                       t.frame_ms_p95);
  }
  if (std::any_of(m.sequences.begin(), m.sequences.end(),
                  [](const SequenceRun& s) { return !s.mask_iou.empty(); }))
    out << "\nMask IoU over time: `fig_mask_iou.png` (scripts/plot_results.py).\n";
  if (const std::string alarms = SequenceAlarmsMarkdown(m); !alarms.empty()) out << "\n" << alarms;
  if (const std::string models = FittedModelsMarkdown(m); !models.empty())
    out << "\nThe user-specific model fitted to each sequence (tracker/hand_measurements.h; "
           "the same hand should measure the same in each):\n\n"
        << models;
  out << "\nPer frame: `diagnostics.csv`; fingertips (the prediction format): "
      << fmt::format("`predictions/{}/<sequence>.txt`; poses: `poses/{}/<sequence>.csv`.\n\n",
                     m.name, m.name);
  std::string warnings;
  for (const SequenceInfo& s : run.sequences)
    for (const std::string& w : s.warnings) warnings += "- " + w + "\n";
  if (!warnings.empty()) out << "Warnings:\n\n" << warnings << "\n";
  out << PicturesMarkdown(run.pictures);
  out << fmt::format("## Config\n\n```json\n{}\n```\n", m.config.dump(2));
  WriteInNewFolder(file, out.str());
}

}  // namespace

namespace {

IoUSummary SummariseIoU(const std::vector<std::optional<double>>& per_frame, int frames) {
  IoUSummary t;
  std::vector<double> iou;
  int good = 0;
  for (const std::optional<double>& v : per_frame) {
    if (!v) continue;
    iou.push_back(*v);
    good += *v >= kGoodIoU;
  }
  t.frames = static_cast<int>(iou.size());
  if (!iou.empty()) t.median = Median(iou);
  if (frames > 0) t.good_fraction = double(good) / frames;
  return t;
}

nlohmann::json IoUJson(const IoUSummary& t) {
  return {{"median", t.median},
          {"frames", t.frames},
          {"fraction_at_least_" + fmt::format("{}", kGoodIoU), t.good_fraction}};
}

}  // namespace

TrackSummary SummariseTrack(const SequenceRun& run) {
  TrackSummary t;
  t.frames = static_cast<int>(run.frames.size());
  std::vector<std::optional<double>> iou;
  std::vector<double> ms;
  for (const MethodFrame& f : run.frames) {
    t.lost_frames += f.lost;
    t.recovery_tried_frames += f.recovery_tried;
    t.reinitialised_frames += f.reinitialised;
    iou.push_back(f.silhouette_iou);
    ms.push_back(f.frame_ms());
  }
  t.iou = SummariseIoU(iou, t.frames);
  std::vector<double> motion;
  for (size_t f = 1; f < run.frames.size(); ++f)
    for (int k = 0; k < 5; ++k)
      motion.push_back(
          (run.frames[f].tips_in_camera[k] - run.frames[f - 1].tips_in_camera[k]).norm());
  if (!motion.empty()) t.tip_motion_mm_median = Median(motion);
  if (!run.mask_iou.empty()) t.mask_iou = SummariseIoU(run.mask_iou, t.frames);
  if (!run.visible_mask_iou.empty())
    t.visible_mask_iou = SummariseIoU(run.visible_mask_iou, t.frames);
  if (t.frames > 0) {
    t.frame_ms_median = Median(ms);
    t.frame_ms_p95 = Percentile(ms, 0.95);
  }
  return t;
}

nlohmann::json TrackSummaryJson(const EvalRun& run) {
  nlohmann::json j = {{"dataset", run.dataset},
                      {"dataset_hash", run.dataset_hash},
                      {"git", run.git},
                      {"threads", run.threads},
                      {"labels", false}};
  if (run.methods.empty()) return j;
  const MethodRun& m = run.methods.front();
  j["method"] = m.name;
  j["config"] = m.config;
  nlohmann::json seqs = nlohmann::json::object();
  for (size_t i = 0; i < m.sequences.size(); ++i) {
    const SequenceRun& s = m.sequences[i];
    const TrackSummary t = SummariseTrack(s);
    nlohmann::json js = {{"frames", t.frames},
                         {"lost_frames", t.lost_frames},
                         {"recovery_tried_frames", t.recovery_tried_frames},
                         {"reinitialised_frames", t.reinitialised_frames},
                         {"silhouette_iou", IoUJson(t.iou)},
                         {"tip_motion_mm_median", t.tip_motion_mm_median},
                         {"frame_ms", {{"median", t.frame_ms_median}, {"p95", t.frame_ms_p95}}}};
    if (t.mask_iou) js["mask_iou"] = IoUJson(*t.mask_iou);
    if (t.visible_mask_iou) js["visible_mask_iou"] = IoUJson(*t.visible_mask_iou);
    if (!s.info.empty()) js["info"] = s.info;
    if (i < run.sequences.size() && !run.sequences[i].warnings.empty())
      js["warnings"] = run.sequences[i].warnings;
    seqs[s.name] = js;
  }
  j["sequences"] = seqs;
  return j;
}

void ScoreHandMasks(const EvalOptions& options, EvalRun& run) {
  if (run.methods.empty()) return;
  const datasets::Recording recording = datasets::FindRecording(options.data_dir);
  for (SequenceRun& s : run.methods.front().sequences) {
    const datasets::Sequence seq = datasets::ReadDepthSequence(recording, s.name, options.read);
    s.mask_iou.clear(), s.visible_mask_iou.clear();
    const bool objects = !seq.object_mask_files.empty();
    for (size_t f = 0; f < s.frames.size() && f < seq.mask_files.size(); ++f) {
      const std::optional<ModelPose>& pose = s.frames[f].model;
      if (!pose) {
        s.mask_iou.push_back(std::nullopt);
        if (objects) s.visible_mask_iou.push_back(std::nullopt);
        continue;
      }
      const std::vector<uint8_t> model =
          HandSilhouette(MakeHandModel(pose->scales), pose->theta, seq.camera);
      const std::vector<uint8_t> hand_mask = datasets::ReadSequenceMask(seq, f);
      s.mask_iou.push_back(SilhouetteIoU(model, hand_mask));
      if (objects) {
        s.visible_mask_iou.push_back(
            SilhouetteIoUOutside(model, hand_mask, datasets::ReadSequenceObjectMask(seq, f)));
      }
    }
  }
}

void WriteTrackOutputs(const EvalRun& run, const fs::path& out_dir) {
  if (run.methods.empty()) return;
  const MethodRun& m = run.methods.front();
  for (const SequenceRun& s : m.sequences) {
    WritePoses(s, out_dir / "poses" / m.name / (s.name + ".csv"));
  }
  WritePredictions(run, out_dir);  // the prediction format, as eval --write-predictions
  WriteDiagnostics(m, out_dir / "diagnostics.csv");
  WriteInNewFolder(out_dir / "summary.json", TrackSummaryJson(run).dump(2) + "\n");
  WriteReport(run, out_dir / "report.md");
}

}  // namespace handtrack::eval
