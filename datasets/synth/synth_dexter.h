// The synthetic Dexter benchmark ("synthdexter", the TEST set: report it, never tune on
// it): real Dexter 1 hand motion, rendered by a benchmark subject's surface model with
// time-of-flight noise, written in the Dexter 1 layout (see dexter_reader.h) so that the
// same reader and runner serve both.
//
// Per sequence: the vendored Dexter 1 labels are converted to the canonical camera axes
// (x and y negated: see PROVENANCE.md), markers that were not annotated are interpolated
// from the neighbouring frames, the subject is fitted to them frame by frame with its own
// kinematics (label_ik.h, subject_pose.h), and each frame is written by synth_writer.h. The
// ground truth written is the fitted subject's own surface points
// (ground_truth_points.h), so it is exact for what is rendered, and every point is valid.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "datasets/synth/label_ik.h"
#include "datasets/synth/synth_writer.h"
#include "datasets/synth/tof_noise.h"
#include "tracker/hand_side.h"

namespace handtrack::datasets {

// The seven Dexter 1 sequences, in the paper's order.
const std::vector<std::string>& Dexter1SequenceNames();

struct SynthOptions {
  std::filesystem::path annotations_dir;  // <name>.txt label files in the Dexter 1 format
  std::filesystem::path out_dir;
  uint64_t seed = 1;
  int subject = 0;                     // SubjectMeasurementsOf(subject); 0 is the default subject
  std::vector<std::string> sequences;  // empty = all seven
  int max_frames = -1;                 // -1 = every labelled frame
  int threads = 0;                     // rendering threads; 0 = hardware concurrency
  // kLeft: every sequence as a left hand, the right hand's scene (and wall) mirrored in the
  // camera frame's x, its labels in <seq>/annotations/left/ (dexter_reader.h).
  HandSide side = HandSide::kRight;
  LabelIkOptions ik;
  TofNoiseOptions noise;
  Eigen::Vector3d wall_normal{0.08, -0.05, 1.0};
  double wall_offset_mm = 850;
};

struct SynthSequenceReport {
  std::string name;
  int frames = 0;
  double ik_residual_median_mm = 0;  // per-frame mean distance of fitted points to labels
  double ik_residual_p95_mm = 0;
  double frames_with_joint_at_limit = 0;  // fraction of frames with a joint held by a limit
};

struct SynthReport {
  std::vector<SynthSequenceReport> sequences;
  double seconds = 0;
};

// Writes the benchmark under options.out_dir (camera.json, synth_info.json,
// contact_sheet.png, <seq>/tof/depth/*.png, <seq>/annotations/Pos3D.txt, Pos2D.txt; a
// left hand's in annotations/left/).
// `progress` receives one line per finished sequence.
SynthReport GenerateSynthDexter(const SynthOptions& options,
                                const std::function<void(const std::string&)>& progress = {});

}  // namespace handtrack::datasets
