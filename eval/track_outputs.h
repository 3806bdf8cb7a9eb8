// Result files of a run without labels (`handtrack track`, EvalOptions::depth_only), of
// its primary (first) method, into out_dir:
//   predictions/<method>/<seq>.txt  one line per frame: x y z of the five fingertips
//                                   (thumb, index, middle, ring, little: joints 1..5), mm,
//                                   camera frame, whitespace-separated (the prediction
//                                   format of `handtrack score`, README)
//   poses/<method>/<seq>.csv        per frame the hand model's user scales and 26 pose
//                                   parameters (columns documented where it is written)
//   diagnostics.csv                 per sequence and frame: lost, recovery tried,
//                                   re-initialised, silhouette IoU, mask IoUs, frame times
//   summary.json                    provenance and config, per sequence the figures below
//   report.md                       the same as a table, the pictures (run.pictures)
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "eval/evaluation.h"

namespace handtrack::eval {

// What a sequence's run says of itself without labels.
// An IoU's frames, median and share of good frames.
struct IoUSummary {
  int frames = 0;            // frames with an IoU
  double median = 0;         // over those frames
  double good_fraction = 0;  // of all frames: IoU >= kGoodIoU (a frame without one is not)
};

struct TrackSummary {
  int frames = 0;
  int lost_frames = 0;            // the method had no hand in range
  int recovery_tried_frames = 0;  // it suspected a failure
  int reinitialised_frames = 0;   // ... and restarted
  IoUSummary iou;                 // the silhouette IoU, of the frames not lost
  double frame_ms_median = 0, frame_ms_p95 = 0;
  // Fingertip jitter: the median over frames f >= 1 and the five fingers of the tip's
  // motion from frame f - 1, mm.
  double tip_motion_mm_median = 0;
  // Against the hand masks (SequenceRun::mask_iou), when the sequence has them, and
  // outside the object (SequenceRun::visible_mask_iou), when it also has object masks.
  std::optional<IoUSummary> mask_iou, visible_mask_iou;
};

inline constexpr double kGoodIoU = 0.6;

TrackSummary SummariseTrack(const SequenceRun& run);

// After the run, for the primary method: each sequence with hand masks
// (datasets/depth_sequence.h) gets per frame the IoU of its model's silhouette
// (MakeHandModel(scales) posed by theta) against the mask, and with object masks too its
// IoU outside the object (SilhouetteIoUOutside). The methods never see a mask.
// Throws datasets::DataError naming a mask file that is bad.
void ScoreHandMasks(const EvalOptions& options, EvalRun& run);

nlohmann::json TrackSummaryJson(const EvalRun& run);

// Throws std::runtime_error naming the file that cannot be written.
void WriteTrackOutputs(const EvalRun& run, const std::filesystem::path& out_dir);

}  // namespace handtrack::eval
