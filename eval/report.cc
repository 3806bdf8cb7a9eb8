#include "eval/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "datasets/file_io.h"
#include "eval/alarms_report.h"
#include "eval/failure_detection.h"
#include "eval/hand_report.h"
#include "eval/hand_scores.h"
#include "eval/pictures.h"
#include "eval/published_results.h"
#include "eval/user_model_report.h"

namespace handtrack::eval {
namespace {

// How each method's failed frames failed (failure_kinds.h), over all sequences.
std::string FailureKindsMarkdown(const std::vector<MethodRun>& methods) {
  std::string out =
      "## How the failed frames failed\n\nThe frames over 25 mm by what their fingertips "
      "say against the labels (`eval/failure_kinds.h`): *mirrored*, the hand seen from its "
      "other side (each tip where the labels have its mirror finger's: thumb and little, "
      "index and ring swapped); *misnamed*, the fingers in another order (e.g. each one "
      "place over); *displaced*, the hand's shape right but all of it moved (e.g. slid down "
      "the forearm); *other*, neither: the pose wrong (an explanation counts when it halves "
      "the frame's error or takes it under 25 mm). Each: frames, and in brackets their part "
      "of the mean error over all frames (mm).\n\n"
      "| method | frames > 25 mm | mirrored | misnamed | displaced | other |\n"
      "|---|---:|---:|---:|---:|---:|\n";
  for (const MethodRun& m : methods) {
    const FailureDetection d = ScoreFailureDetection(m.sequences);
    out += fmt::format("| {} | {} |", m.name, d.failed);
    for (const FailureKind k : kFailedKinds) {
      const int i = static_cast<int>(k);
      out += fmt::format(" {} ({:.2f}) |", d.kinds[i], d.kinds_mean_error_mm[i]);
    }
    out += "\n";
  }
  return out + "\n";
}

nlohmann::json SequenceJson(const SequenceScore& s) {
  return {{"frames", s.frames},
          {"valid_frames", s.valid_frames},
          {"mean_error_mm", s.mean_error_mm},
          {"pct_below_mm", PctBelowJson(s)},
          {"frame_ms", {{"median", s.frame_ms_median}, {"p95", s.frame_ms_p95}}}};
}

struct StageTimes {
  double preprocess_median = 0, preprocess_p95 = 0, optimize_median = 0, optimize_p95 = 0,
         frame_p95 = 0;
  // The frames where the method tried to recover from a failure, and the others: the
  // recovery attempts are what sets the tail.
  int frames = 0, recovery_frames = 0;
  double recovery_median = 0, other_median = 0, other_p95 = 0;
  // The optimiser's iterations per frame, over the frames that give them (none: 0 frames).
  int iteration_frames = 0;
  double iterations_median = 0, iterations_mean = 0, iterations_p95 = 0;
};

StageTimes Stages(const MethodRun& m) {
  std::vector<double> pre, opt, total, recovery, other, iterations;
  for (const SequenceRun& s : m.sequences) {
    for (const MethodFrame& f : s.frames) {
      pre.push_back(f.preprocess_ms), opt.push_back(f.optimize_ms), total.push_back(f.frame_ms());
      (f.recovery_tried ? recovery : other).push_back(f.frame_ms());
      if (f.iterations) iterations.push_back(*f.iterations);
    }
  }
  StageTimes t{Median(pre), Percentile(pre, 0.95), Median(opt), Percentile(opt, 0.95),
               Percentile(total, 0.95)};
  t.frames = static_cast<int>(total.size()), t.recovery_frames = static_cast<int>(recovery.size());
  if (!recovery.empty()) t.recovery_median = Median(recovery);
  if (!other.empty()) t.other_median = Median(other), t.other_p95 = Percentile(other, 0.95);
  t.iteration_frames = static_cast<int>(iterations.size());
  if (!iterations.empty()) {
    t.iterations_median = Median(iterations), t.iterations_p95 = Percentile(iterations, 0.95);
    for (const double n : iterations) t.iterations_mean += n / iterations.size();
  }
  return t;
}

nlohmann::json MethodJson(const MethodRun& m) {
  nlohmann::json seqs = nlohmann::json::object();
  for (const SequenceRun& s : m.sequences) {
    seqs[s.name] = SequenceJson(s.score);
    if (!s.info.empty()) seqs[s.name]["info"] = s.info;
    if (const auto side = TrackedSide(s)) seqs[s.name]["tracked_side"] = HandSideName(*side);
    if (!s.errors_mm.empty())
      seqs[s.name]["failure_detection"] = FailureDetectionJson(ScoreFailureDetection({&s, 1}));
    if (!s.hands.empty()) {
      seqs[s.name]["hands"] = SequenceHandsJson(s);
      seqs[s.name]["hands_swapped_frames"] = SwappedFrames(s);
    }
  }
  const StageTimes t = Stages(m);
  nlohmann::json j = {
      {"description", m.description},
      {"config", m.config},
      {"sequences", seqs},
      {"overall",
       {{"mean_error_mm", m.overall.mean_error_mm},
        {"mean_error_mm_all_frames", m.overall.mean_error_mm_all_frames},
        {"frame_ms_median", m.overall.frame_ms_median},
        {"frame_ms_p95", t.frame_p95},
        {"preprocess_ms", {{"median", t.preprocess_median}, {"p95", t.preprocess_p95}}},
        {"optimize_ms", {{"median", t.optimize_median}, {"p95", t.optimize_p95}}},
        {"frame_ms_recovery_tried", {{"frames", t.recovery_frames}, {"median", t.recovery_median}}},
        {"frame_ms_no_recovery_attempt",
         {{"frames", t.frames - t.recovery_frames},
          {"median", t.other_median},
          {"p95", t.other_p95}}}}}};
  j["overall"]["failure_detection"] = FailureDetectionJson(ScoreFailureDetection(m.sequences));
  if (t.iteration_frames > 0)
    j["overall"]["iterations"] = {{"frames", t.iteration_frames},
                                  {"median", t.iterations_median},
                                  {"mean", t.iterations_mean},
                                  {"p95", t.iterations_p95}};
  if (const nlohmann::json hands = OverallHandsJson(m); !hands.is_null())
    j["overall"]["hands"] = hands;
  return j;
}

// The paper's timings (results/paper_dexter1.json "timing"): preprocessing, and the
// optimisation's range, in ms; nullopt when the file does not give them.
struct PaperTiming {
  double preprocess_ms = 0, optimize_min_ms = 0, optimize_max_ms = 0;
};
std::optional<PaperTiming> PaperTimingOf(const nlohmann::json& paper) {
  if (!paper.contains("timing")) return std::nullopt;
  const nlohmann::json& t = paper["timing"];
  if (!t.contains("preprocess_ms") || !t.contains("optimize_ms")) return std::nullopt;
  return PaperTiming{t["preprocess_ms"].get<double>(), t["optimize_ms"].value("min", 0.0),
                     t["optimize_ms"].value("max", 0.0)};
}

std::string Cell(const std::optional<double>& v) { return v ? fmt::format("{:.3f}", *v) : ""; }

// A name as a CSV field: quoted (RFC 4180) when it holds a comma, a quote or a line break,
// as a sweep's configuration names do ("key=v1,key2=v2").
std::string NameCell(const std::string& name) {
  if (name.find_first_of(",\"\r\n") == std::string::npos) return name;
  std::string quoted = "\"";
  for (const char c : name) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void WritePerFrameCsv(const EvalRun& run, const std::filesystem::path& file) {
  // Columns: method; sequence; frame (0-based index in the sequence); error_mm (mean over
  // the valid fingertips, empty when the frame has no valid label); thumb_mm .. little_mm
  // (per-fingertip Euclidean error, empty when that label is missing); preprocess_ms and
  // optimize_ms (wall time of the method's two stages); lost (1 when the method reported
  // no hand in the frame); reinitialised (1 when it detected a failure and restarted);
  // recovery_tried (1 when it suspected a failure and tried to restart); silhouette_iou
  // (the method's own model-data silhouette IoU, empty when it has none); iterations (of
  // its optimiser on the frame, empty when it has none); alarms (the failure triggers that
  // fired, "+"-joined, e.g. iou_drop+sim; empty when none or the method does not say;
  // tracker/failure_detector.h); failure_kind (of a frame over 25 mm, how it failed:
  // mirrored, misnamed, displaced or other, eval/failure_kinds.h; empty otherwise). A
  // dataset with
  // two-hand sequences has four more: side (of the method's own hand, which the columns
  // above are of; empty when the method does not say); right_error_mm and left_error_mm
  // (each labelled hand against the method's hand of its side, empty when unscored: no
  // label, no such hand, or a single-hand sequence); hands_overlap_px (pixels where the
  // two hands meet in the image; empty without annotations/hands_overlap.txt).
  const bool two_hands = HasTwoHandSequences(run);
  std::string out =
      "method,sequence,frame,error_mm,thumb_mm,index_mm,middle_mm,ring_mm,little_mm,"
      "preprocess_ms,optimize_ms,lost,reinitialised,recovery_tried,silhouette_iou,iterations,"
      "alarms,failure_kind";
  out += two_hands ? ",side,right_error_mm,left_error_mm,hands_overlap_px\n" : "\n";
  for (const MethodRun& m : run.methods) {
    for (size_t i = 0; i < m.sequences.size(); ++i) {
      const SequenceRun& s = m.sequences[i];
      for (size_t f = 0; f < s.frames.size(); ++f) {
        const auto& t = s.tip_errors_mm[f];
        const FailureKind kind =
            f < s.failure_kinds.size() ? s.failure_kinds[f] : FailureKind::kNone;
        out += fmt::format(
            "{},{},{},{},{},{},{},{},{},{:.4f},{:.4f},{},{},{},{},{},{},{}", NameCell(m.name),
            NameCell(s.name), f, Cell(s.errors_mm[f]), Cell(t[0]), Cell(t[1]), Cell(t[2]),
            Cell(t[3]), Cell(t[4]), s.frames[f].preprocess_ms, s.frames[f].optimize_ms,
            s.frames[f].lost ? 1 : 0, s.frames[f].reinitialised ? 1 : 0,
            s.frames[f].recovery_tried ? 1 : 0, Cell(s.frames[f].silhouette_iou),
            s.frames[f].iterations ? std::to_string(*s.frames[f].iterations) : "",
            NameCell(s.frames[f].alarms), kind == FailureKind::kNone ? "" : FailureKindName(kind));
        if (two_hands) {
          std::array<std::optional<double>, 2> hand_mm;  // right, left
          for (const HandRun& h : s.hands) hand_mm[h.side == HandSide::kLeft] = h.errors_mm[f];
          const std::vector<int>& overlap =
              i < run.sequences.size() ? run.sequences[i].hands_overlap_px : std::vector<int>{};
          out +=
              fmt::format(",{},{},{},{}", s.frames[f].side ? HandSideName(*s.frames[f].side) : "",
                          Cell(hand_mm[0]), Cell(hand_mm[1]),
                          f < overlap.size() ? std::to_string(overlap[f]) : "");
        }
        out += "\n";
      }
    }
  }
  datasets::WriteFileAtomically(file, out);
}

// What the dataset is for, from its synth_info.json: tuning (development) or reporting (test).
std::string DatasetRoleLine(const nlohmann::json& info) {
  const std::string role = info.value("role", "");
  std::string line;
  if (role == "development") {
    line = "Role: **development** set: tune and choose settings here.";
  } else if (role == "test") {
    line =
        "Role: **test** set: report it; no setting is chosen on it (tuning is done on the "
        "development set, synthdev).";
  } else {
    line = "Role: not stated (the dataset has no synth_info.json).";
  }
  if (info.contains("motion"))
    line += fmt::format(" Motion: {}.", info["motion"].get<std::string>());
  if (info.contains("subjects") && info["subjects"].is_object()) {
    std::string subjects;
    for (const auto& [id, m] : info["subjects"].items()) {
      subjects +=
          fmt::format("{}{} ({:.0f} mm long, palm {:.0f} mm wide)", subjects.empty() ? "" : ", ",
                      id, m.value("hand_length_mm", 0.0), m.value("palm_width_mm", 0.0));
    }
    line += " Subjects: " + subjects +
            ", posed by the benchmark's own kinematics (datasets/synth/subject_pose.h), not the "
            "tracker's.";
  }
  return line;
}

// The methods' own per-sequence facts (SequenceRun::info: recovery counts, user scales,
// side decision...), one row per fact (its JSON path) and a column per sequence; empty
// when no sequence has any.
std::string DetailsTable(const std::vector<SequenceRun>& sequences) {
  std::vector<std::string> keys;
  std::vector<nlohmann::json> flat;
  for (const SequenceRun& s : sequences) {
    flat.push_back(s.info.empty() ? nlohmann::json::object() : s.info.flatten());
    for (const auto& [key, value] : flat.back().items())
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
  if (keys.empty()) return "";
  std::string md = "Details (each method's own facts of a sequence):\n\n| |";
  std::string rule = "|---|";
  for (const SequenceRun& s : sequences) md += " " + s.name + " |", rule += "---:|";
  md += "\n" + rule + "\n";
  for (const std::string& key : keys) {
    std::string path = key.substr(1);  // a JSON pointer, "/hands/left/..."
    std::replace(path.begin(), path.end(), '/', '.');
    md += "| `" + path + "` |";
    for (const nlohmann::json& f : flat) {
      if (!f.contains(key))
        md += " - |";
      else if (f[key].is_number_float())
        md += fmt::format(" {:.4g} |", f[key].get<double>());
      else if (f[key].is_string())
        md += " " + f[key].get<std::string>() + " |";
      else
        md += " " + f[key].dump() + " |";
    }
    md += "\n";
  }
  return md + "\n";
}

void WriteReportMd(const EvalRun& run, const std::filesystem::path& file) {
  std::ostringstream out;
  out << "# Fingertip accuracy\n\n";
  out << fmt::format("Dataset `{}` ({}), code `{}`.\n\n", run.dataset, run.dataset_hash, run.git);
  out << DatasetRoleLine(run.dataset_info) << "\n\n";
  out << "Error: per frame the mean Euclidean distance of the valid fingertips (mm); "
         "% = share of frames with error below 15/20/25/30 mm (the paper's Table 1).";
  if (run.paper.contains("overall_mean_error_mm") && run.paper["overall_mean_error_mm"].is_number())
    out << fmt::format(" The paper reports {:.2f} mm overall on real Dexter 1.",
                       run.paper["overall_mean_error_mm"].get<double>());
  out << "\n\n";
  if (run.predictions) {
    // What was scored: files of another program, read as the options said.
    const PredictionSource& p = *run.predictions;
    out << fmt::format(
        "Scored from predictions (`handtrack score`): `{}/<sequence>.txt`; fingertips = "
        "joints {} (1-based: thumb, index, middle, ring, little); prediction axes relative "
        "to the labels: **{}** (applied to the predictions). No frame times: the "
        "predictions carry none.\n\n",
        p.dir.generic_string(), fmt::join(p.tips_1based, ", "), datasets::LabelAxesName(p.axes));
  }
  // Every method side by side: mean error per sequence, and how often it restarted.
  out << "## Summary (mean error, mm)\n\n| method |";
  for (const SequenceInfo& s : run.sequences) out << " " << s.name << " |";
  out << " overall | frames tried recovery | re-initialised | frames > 25 mm | of them not "
         "tried |\n|---|";
  for (size_t i = 0; i < run.sequences.size() + 5; ++i) out << "---:|";
  out << "\n";
  for (const MethodRun& m : run.methods) {
    out << "| " << m.name << " |";
    int tried = 0, reinitialised = 0;
    for (const SequenceRun& s : m.sequences) {
      out << fmt::format(" {:.2f} |", s.score.mean_error_mm);
      for (const MethodFrame& f : s.frames)
        tried += f.recovery_tried, reinitialised += f.reinitialised;
    }
    const FailureDetection d = ScoreFailureDetection(m.sequences);
    out << fmt::format(" **{:.2f}** | {} | {} | {} | {} |\n", m.overall.mean_error_mm, tried,
                       reinitialised, d.failed, d.failed_missed);
  }
  out << "\nFrames > 25 mm: the frames that failed (the labels say so, the method does not "
         "see them); of them not tried: where the method did not even try to recover, its "
         "failure detector silent (`failure_detection.h`).\n\n";
  out << FailureKindsMarkdown(run.methods);
  out << AlarmsMarkdown(run.methods);
  if (HasTwoHandSequences(run))
    out << "Two-hand sequences: each frame's error here is of the method's own hand (a "
           "two-hand method's right hand) against the labels of its side; every hand is in "
           "\"Two hands\" below.\n\n";
  // The legend: what each row is (e.g. the paper's method as published, or the project's
  // default tracker).
  bool described = false;
  for (const MethodRun& m : run.methods) {
    if (m.description.empty()) continue;
    out << fmt::format("- **{}**: {}\n", m.name, m.description);
    described = true;
  }
  if (described) out << "\n";
  out << TwoHandsMarkdown(run) << HandSideMarkdown(run) << UserModelMarkdown(run);
  for (const MethodRun& m : run.methods) {
    out << fmt::format("## {}\n\n", m.name);
    if (!m.description.empty()) out << fmt::format("*{}*\n\n", m.description);
    out << "| sequence | frames | scored | mean error (mm) | <15 mm | <20 mm | <25 mm | <30 mm | "
           "frame ms (median) | frame ms (p95) |\n";
    out << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const SequenceRun& s : m.sequences) {
      const SequenceScore& c = s.score;
      // Scored predictions carry no frame times.
      const std::string times =
          run.predictions ? "– | –"
                          : fmt::format("{:.3f} | {:.3f}", c.frame_ms_median, c.frame_ms_p95);
      out << fmt::format("| {} | {} | {} | {:.2f} | {:.1f}% | {:.1f}% | {:.1f}% | {:.1f}% | {} |\n",
                         s.name, c.frames, c.valid_frames, c.mean_error_mm, c.pct_below[0],
                         c.pct_below[1], c.pct_below[2], c.pct_below[3], times);
    }
    out << fmt::format("| **overall** (mean of sequences) | | | **{:.2f}** | | | | | {:.3f} | |\n",
                       m.overall.mean_error_mm, m.overall.frame_ms_median);
    out << fmt::format("| overall (all frames) | | | {:.2f} | | | | | | |\n\n",
                       m.overall.mean_error_mm_all_frames);
    out << "frames: frames the method gave; scored: those with at least one valid fingertip "
           "label, over which the error and the % are taken.\n\n";
    const StageTimes t = Stages(m);
    if (m.overall.frame_ms_median > 0) {
      out << fmt::format(
          "Frame time (one core per sequence, {} thread(s)): median {:.2f} ms, p95 {:.2f} "
          "ms; preprocessing median {:.2f} ms (p95 {:.2f}), optimisation median {:.2f} ms (p95 "
          "{:.2f}).",
          run.threads, m.overall.frame_ms_median, t.frame_p95, t.preprocess_median,
          t.preprocess_p95, t.optimize_median, t.optimize_p95);
      if (const auto paper = PaperTimingOf(run.paper)) {
        const double low = paper->preprocess_ms + paper->optimize_min_ms;
        const double high = paper->preprocess_ms + paper->optimize_max_ms;
        out << fmt::format(
            " The paper: {:g} ms + {:g}-{:g} ms, i.e. {:g}-{:g} ms a frame; the median here is "
            "{:.0f}-{:.0f}x less. Not like for like: the paper timed its own CPU of 2014 on real "
            "Dexter 1 frames, this is another machine and this dataset's frames.",
            paper->preprocess_ms, paper->optimize_min_ms, paper->optimize_max_ms, low, high,
            low / m.overall.frame_ms_median, high / m.overall.frame_ms_median);
      }
      out << "\n\n";
    }
    if (t.recovery_frames > 0)
      out << fmt::format(
          "Frames with a recovery attempt: {} of {} ({:.0f}%), median {:.2f} ms; the others: "
          "median {:.2f} ms, p95 {:.2f} ms.\n\n",
          t.recovery_frames, t.frames, 100.0 * t.recovery_frames / t.frames, t.recovery_median,
          t.other_median, t.other_p95);
    if (t.iteration_frames > 0)
      out << fmt::format(
          "Optimiser iterations per frame (of the run whose pose the frame gave; "
          "`iterations` in per_frame.csv): median {:.0f}, mean {:.1f}, p95 {:.0f}, over {} "
          "frames.\n\n",
          t.iterations_median, t.iterations_mean, t.iterations_p95, t.iteration_frames);
    out << DetailsTable(m.sequences);
    out << fmt::format("Config:\n\n```json\n{}\n```\n\n", m.config.dump(2));
  }
  if (!run.methods.empty() && run.paper.contains("sequences")) {
    // The paper's Table 1 beside ours (primary method). The paper gives no per-sequence
    // mean (only Fig. 5's bars): "not given"; "–" only where the file lacks a figure.
    const MethodRun& m = run.methods.front();
    const nlohmann::json& paper_seqs = run.paper["sequences"];
    auto paper_value = [&](const std::string& seq, const std::string& key,
                           const std::string& sub) -> std::string {
      if (!paper_seqs.contains(seq) || !paper_seqs[seq].contains(key)) return "–";
      const nlohmann::json* v = &paper_seqs[seq][key];
      if (!sub.empty()) {
        if (!v->contains(sub)) return "–";
        v = &(*v)[sub];
      }
      if (v->is_null() && key == "mean_error_mm") return "not given";
      if (!v->is_number()) return "–";
      return key == "frames" ? fmt::format("{}", v->get<int>())
                             : fmt::format("{:.1f}", v->get<double>());
    };
    out << fmt::format("## Against the paper (Table 1), {} vs the paper's published figures\n\n",
                       m.name);
    out << "| sequence | frames scored | mean error (mm) | <15 mm | <20 mm | <25 mm | <30 mm "
           "|\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const SequenceRun& s : m.sequences) {
      const SequenceScore& c = s.score;
      out << fmt::format(
          "| {} | {} / {} | {:.2f} / {} | {:.1f} / {} | {:.1f} / {} | {:.1f} / {} | {:.1f} / {} "
          "|\n",
          s.name, c.valid_frames, paper_value(s.name, "frames", ""), c.mean_error_mm,
          paper_value(s.name, "mean_error_mm", ""), c.pct_below[0],
          paper_value(s.name, "pct_below_mm", "15"), c.pct_below[1],
          paper_value(s.name, "pct_below_mm", "20"), c.pct_below[2],
          paper_value(s.name, "pct_below_mm", "25"), c.pct_below[3],
          paper_value(s.name, "pct_below_mm", "30"));
    }
    const std::string overall =
        run.paper.contains("overall_mean_error_mm") &&
                run.paper["overall_mean_error_mm"].is_number()
            ? fmt::format("{:.2f}", run.paper["overall_mean_error_mm"].get<double>())
            : "–";
    out << fmt::format("| **overall** | | **{:.2f}** / {} | | | | |\n\n", m.overall.mean_error_mm,
                       overall);
    out << fmt::format(
        "Each cell: ours / the paper's ({}). The paper's figures are on real Dexter 1, ours on "
        "the dataset above.",
        kPaperReferenceFile);
    if (run.paper.contains("per_sequence_mean_error"))
      out << fmt::format(" Per-sequence means: {}.",
                         run.paper["per_sequence_mean_error"].get<std::string>());
    if (run.paper.contains("frames_note"))
      out << fmt::format(" Frames: {}", run.paper["frames_note"].get<std::string>());
    out << "\n\n";
  }
  out << PublishedResultsMarkdown(run);
  out << "## Sequences\n\n| sequence | label frames | label axes | points agreeing with depth | "
         "warnings |\n|---|---:|---|---:|---|\n";
  for (const SequenceInfo& s : run.sequences) {
    const auto& a = s.axis_check;
    std::string warnings;
    for (const std::string& w : s.warnings) warnings += (warnings.empty() ? "" : "; ") + w;
    // Without depth there is nothing to check the axes against: say where they came from.
    const std::string axes =
        a.without_depth
            ? fmt::format("{} ({}; no depth to check)", datasets::LabelAxesName(a.chosen),
                          a.overridden ? "--label-axes" : "default")
            : fmt::format("{}{}", datasets::LabelAxesName(a.chosen),
                          a.overridden ? " (override)" : "");
    const std::string agreeing =
        a.without_depth
            ? "no depth"
            : fmt::format("{:.1f}% of {}", 100 * a.agree_fraction[static_cast<int>(a.chosen)],
                          a.points_tested);
    out << fmt::format("| {} | {} | {} | {} | {} |\n", s.name, s.label_frames, axes, agreeing,
                       warnings);
  }
  if (!run.warnings.empty()) {
    out << "\nWarnings:\n\n";
    for (const std::string& w : run.warnings) out << "- " << w << "\n";
  }
  if (!run.pictures.empty()) out << "\n" << PicturesMarkdown(run.pictures);
  datasets::WriteFileAtomically(file, out.str());
}

}  // namespace

nlohmann::json PctBelowJson(const SequenceScore& score) {
  nlohmann::json pct;
  for (size_t k = 0; k < kErrorThresholdsMm.size(); ++k)
    pct[std::to_string(kErrorThresholdsMm[k])] = score.pct_below[k];
  return pct;
}

nlohmann::json SummaryJson(const EvalRun& run) {
  // A method's JSON with, of a synthetic dataset, its user model's error against the
  // subjects' measurements.
  auto method_json = [&](const MethodRun& m) {
    nlohmann::json j = MethodJson(m);
    if (nlohmann::json e = UserModelErrorJson(run, m); !e.is_null()) j["overall"]["user_model"] = e;
    return j;
  };
  nlohmann::json methods = nlohmann::json::object();
  for (const MethodRun& m : run.methods) methods[m.name] = method_json(m);
  nlohmann::json j = {{"dataset", run.dataset},
                      {"dataset_hash", run.dataset_hash},
                      {"dataset_role", run.dataset_info.value("role", "")},
                      {"git", run.git},
                      {"threads", run.threads}};
  if (!run.methods.empty()) {
    const nlohmann::json primary = method_json(run.methods.front());
    j["method"] = run.methods.front().name;
    j["config"] = primary["config"];
    j["sequences"] = primary["sequences"];
    j["overall"] = primary["overall"];
  }
  j["methods"] = methods;
  if (run.predictions) {
    j["predictions"] = {{"dir", run.predictions->dir.generic_string()},
                        {"tips_1based", run.predictions->tips_1based},
                        {"pred_axes", datasets::LabelAxesName(run.predictions->axes)}};
  }
  nlohmann::json labels = nlohmann::json::object();
  for (const SequenceInfo& s : run.sequences) {
    std::vector<std::string> sides;
    for (HandSide side : s.labelled_sides) sides.emplace_back(HandSideName(side));
    labels[s.name] = {
        {"frames", s.label_frames},
        {"axes", datasets::LabelAxesName(s.axis_check.chosen)},
        {"hands", sides},
        {"axes_from",
         s.axis_check.without_depth
             ? (s.axis_check.overridden ? "--label-axes, no depth" : "default, no depth")
             : (s.axis_check.overridden ? "--label-axes" : "checked against depth")}};
  }
  j["labels"] = labels;
  j["published_real_dexter1"] = PublishedResultsJson(run);
  return j;
}

void PrepareOutputFolder(const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    throw std::runtime_error(
        fmt::format("{}: cannot create the output folder: {}", out_dir.string(), ec.message()));
  }
  if (!std::filesystem::is_directory(out_dir, ec)) {
    throw std::runtime_error(
        fmt::format("{}: the output folder is not a directory", out_dir.string()));
  }
  const std::filesystem::path probe = out_dir / ".handtrack_write_test";
  if (!std::ofstream(probe)) {
    throw std::runtime_error(
        fmt::format("{}: cannot write in the output folder", out_dir.string()));
  }
  std::filesystem::remove(probe, ec);
  datasets::RemoveStaleTemporaryFiles(out_dir);  // a killed run's (file_io.h)
}

void WriteEvalOutputs(const EvalRun& run, const std::filesystem::path& out_dir) {
  PrepareOutputFolder(out_dir);
  datasets::WriteFileAtomically(out_dir / "summary.json", SummaryJson(run).dump(2) + "\n");
  WritePerFrameCsv(run, out_dir / "per_frame.csv");
  WriteReportMd(run, out_dir / "report.md");
}

}  // namespace handtrack::eval
