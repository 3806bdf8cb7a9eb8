#include "datasets/synth/synth_dexter.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "datasets/camera_file.h"
#include "datasets/contact_sheet.h"
#include "datasets/label_axes.h"
#include "datasets/label_text.h"

namespace handtrack::datasets {
namespace {

// Dexter 1's labels, read as (x, y, z), are a right hand with the palm towards the camera
// in a frame with x left and y up; negating x and y gives the canonical OpenCV axes and
// keeps it a right hand (see datasets/dexter1_annotations/PROVENANCE.md for the check).
constexpr LabelAxes kDexterLabelAxes = LabelAxes::kNegateXY;

// Markers that were not annotated, filled in by linear interpolation between the nearest
// annotated frames before and after (held at the ends), so that the subject moves through
// such gaps smoothly instead of being fitted to the few points left.
std::vector<LabelFrame> FillMissingMarkers(const std::vector<LabelFrame>& labels) {
  std::vector<LabelFrame> out = labels;
  const int n = static_cast<int>(labels.size());
  for (int i = 0; i < kNumLabelPoints; ++i) {
    int before = -1;
    for (int f = 0; f < n; ++f) {
      if (labels[f].valid[i]) {
        before = f;
        continue;
      }
      int after = f + 1;
      while (after < n && !labels[after].valid[i]) ++after;
      if (before < 0 && after >= n) continue;  // never annotated: stays missing
      const Eigen::Vector3d& a = labels[before >= 0 ? before : after].point_mm[i];
      const Eigen::Vector3d& b = labels[after < n ? after : before].point_mm[i];
      const double t = (before >= 0 && after < n) ? double(f - before) / (after - before) : 0.0;
      out[f].point_mm[i] = a + t * (b - a);
      out[f].valid[i] = true;
    }
  }
  return out;
}

double MeanResidual(const std::array<Eigen::Vector3d, 6>& fitted, const LabelFrame& labels) {
  double sum = 0;
  int n = 0;
  for (int i = 0; i < kNumLabelPoints; ++i) {
    if (labels.valid[i]) sum += (fitted[i] - labels.point_mm[i]).norm(), ++n;
  }
  return n > 0 ? sum / n : 0;
}

}  // namespace

const std::vector<std::string>& Dexter1SequenceNames() {
  static const std::vector<std::string> kNames = {"adbadd", "fingercount", "fingerwave", "flexex1",
                                                  "pinch",  "random",      "tigergrasp"};
  return kNames;
}

SynthReport GenerateSynthDexter(const SynthOptions& options,
                                const std::function<void(const std::string&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string>& names =
      options.sequences.empty() ? Dexter1SequenceNames() : options.sequences;
  const SubjectHand subject = MakeSubject(SubjectMeasurementsOf(options.subject));
  std::filesystem::create_directories(options.out_dir);
  WriteCameraJson(options.out_dir / "camera.json", Senz3dIntrinsics());

  SynthReport report;
  std::vector<ContactTile> tiles;
  nlohmann::json info_sequences = nlohmann::json::object();
  for (size_t s = 0; s < names.size(); ++s) {
    const std::string& name = names[s];
    const auto all_labels = ReadPos3D(options.annotations_dir / (name + ".txt"));
    const size_t n = options.max_frames >= 0
                         ? std::min(all_labels.size(), static_cast<size_t>(options.max_frames))
                         : all_labels.size();

    // Fit the subject to the (gap-filled) labels frame by frame, each from the last.
    std::vector<LabelFrame> labels(n);
    for (size_t f = 0; f < n; ++f) labels[f] = ApplyLabelAxes(kDexterLabelAxes, all_labels[f]);
    const std::vector<LabelFrame> targets = FillMissingMarkers(labels);
    SyntheticSequence sequence{name, subject, {}, options.wall_normal, options.wall_offset_mm};
    std::vector<double> residuals;  // against the labels that were really annotated
    int frames_at_limit = 0;
    std::array<int, kNumSubjectDofs> dof_at_limit{};
    std::optional<SubjectPose> previous;
    for (size_t f = 0; f < n; ++f) {
      const LabelIkResult fit = FitLabels(subject, targets[f], previous, options.ik);
      previous = fit.pose;
      sequence.poses.push_back(fit.pose);
      if (std::count(fit.at_limit.begin(), fit.at_limit.end(), true) > 0) ++frames_at_limit;
      for (int i = 0; i < kNumSubjectDofs; ++i) dof_at_limit[i] += fit.at_limit[i];
      if (std::count(labels[f].valid.begin(), labels[f].valid.end(), true) > 0)
        residuals.push_back(MeanResidual(fit.surface_points, labels[f]));
    }
    WrittenSequence written =
        WriteSyntheticSequence(options.out_dir, sequence, options.noise, options.seed,
                               static_cast<int>(s), options.threads);
    for (ContactTile& t : written.tiles)
      if (tiles.size() < 8) tiles.push_back(std::move(t));

    SynthSequenceReport seq{name, static_cast<int>(n), Percentile(residuals, 0.5),
                            Percentile(residuals, 0.95), n > 0 ? double(frames_at_limit) / n : 0.0};
    report.sequences.push_back(seq);
    // Which joints the subject's limits hold, and how often (most are natural ends of
    // motion: a straight finger's PIP, the thumb's opposition at rest).
    nlohmann::json held = nlohmann::json::object();
    for (int i = 0; i < kNumSubjectDofs; ++i) {
      if (dof_at_limit[i] > 0) held[SubjectDofs()[i].name] = double(dof_at_limit[i]) / n;
    }
    info_sequences[name] = {{"frames", seq.frames},
                            {"subject", options.subject},
                            {"ik_residual_median_mm", seq.ik_residual_median_mm},
                            {"ik_residual_p95_mm", seq.ik_residual_p95_mm},
                            {"frames_with_joint_at_subject_limit", seq.frames_with_joint_at_limit},
                            {"frames_with_joint_at_subject_limit_by_joint", held},
                            {"fingertip_speed", FingertipSpeed(written.truth)}};
    if (progress) {
      progress(
          fmt::format("synth: {:<12} {:4d} frames, IK residual median {:.2f} mm, p95 {:.2f} mm, "
                      "{:.0f}% of frames with a joint at a limit",
                      name, seq.frames, seq.ik_residual_median_mm, seq.ik_residual_p95_mm,
                      100 * seq.frames_with_joint_at_limit));
    }
  }
  WriteContactSheet(options.out_dir / "contact_sheet.png", tiles);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const nlohmann::json info = {
      {"dataset", "synthdexter"},
      {"role", "test"},
      {"motion",
       "the real Dexter 1 labels (datasets/dexter1_annotations), fitted by inverse kinematics"},
      {"seed", options.seed},
      {"subjects", {{std::to_string(options.subject), subject.measurements.ToJson()}}},
      {"label_axes_of_source", LabelAxesName(kDexterLabelAxes)},
      {"noise", NoiseJson(options.noise)},
      {"sequences", info_sequences}};
  std::ofstream(options.out_dir / "synth_info.json") << info.dump(2) << "\n";
  return report;
}

}  // namespace handtrack::datasets
