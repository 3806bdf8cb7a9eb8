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
#include "datasets/synth/dexter_fit.h"
#include "datasets/synth/scene_mirror.h"

namespace handtrack::datasets {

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
    const DexterFit fit = FitDexterSequence(subject, options.annotations_dir / (name + ".txt"),
                                            options.max_frames, options.ik);
    const size_t n = fit.poses.size();
    const bool left = options.side == HandSide::kLeft;
    // A left hand: the right hand's scene mirrored, the wall with it.
    SyntheticSequence sequence{name,
                               {{options.side, subject, fit.poses}},
                               {},
                               left ? MirrorX(options.wall_normal) : options.wall_normal,
                               options.wall_offset_mm};
    WrittenSequence written =
        WriteSyntheticSequence(options.out_dir, sequence, options.noise, options.seed,
                               static_cast<int>(s), options.threads);
    for (ContactTile& t : written.tiles)
      if (tiles.size() < 8) tiles.push_back(std::move(t));

    SynthSequenceReport seq{name, static_cast<int>(n), Percentile(fit.residuals_mm, 0.5),
                            Percentile(fit.residuals_mm, 0.95),
                            n > 0 ? double(fit.frames_at_limit) / n : 0.0};
    report.sequences.push_back(seq);
    // Which joints the subject's limits hold, and how often (most are natural ends of
    // motion: a straight finger's PIP, the thumb's opposition at rest).
    nlohmann::json held = nlohmann::json::object();
    for (int i = 0; i < kNumSubjectDofs; ++i) {
      if (fit.dof_at_limit[i] > 0) held[SubjectDofs()[i].name] = double(fit.dof_at_limit[i]) / n;
    }
    info_sequences[name] = {{"frames", seq.frames},
                            {"subject", options.subject},
                            {"ik_residual_median_mm", seq.ik_residual_median_mm},
                            {"ik_residual_p95_mm", seq.ik_residual_p95_mm},
                            {"frames_with_joint_at_subject_limit", seq.frames_with_joint_at_limit},
                            {"frames_with_joint_at_subject_limit_by_joint", held},
                            {"fingertip_speed", FingertipSpeed(written.truth[0])}};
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

  nlohmann::json info = {
      {"dataset", "synthdexter"},
      {"role", "test"},
      {"motion",
       "the real Dexter 1 labels (datasets/dexter1_annotations), fitted by inverse kinematics"},
      {"seed", options.seed},
      {"subjects", {{std::to_string(options.subject), subject.measurements.ToJson()}}},
      {"label_axes_of_source", LabelAxesName(kDexterLabelAxes)},
      {"noise", NoiseJson(options.noise)},
      {"sequences", info_sequences}};
  // Only a mirrored set says so: the right-hand one's file stays as it was before left hands.
  if (options.side == HandSide::kLeft) {
    info["side"] = std::string(HandSideName(options.side));
    info["mirror"] = "each right-hand scene mirrored in the camera frame's x (scene_mirror.h)";
  }
  std::ofstream(options.out_dir / "synth_info.json") << info.dump(2) << "\n";
  return report;
}

}  // namespace handtrack::datasets
