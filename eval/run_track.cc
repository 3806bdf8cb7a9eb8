#include "eval/run_track.h"

#include <fmt/format.h>

#include "eval/config_io.h"
#include "eval/report.h"
#include "eval/track_outputs.h"
#include "eval/tracker_method.h"

namespace handtrack::eval {
namespace {

std::string IoUText(std::string_view name, const std::optional<IoUSummary>& iou) {
  if (!iou) return "";
  return fmt::format(", {} IoU median {:.3f} ({:.1f}% >= {})", name, iou->median,
                     100 * iou->good_fraction, kGoodIoU);
}

}  // namespace

int RunTrackCommand(const TrackCommandOptions& o) {
  EvalOptions options = MakeEvalOptions(o.run);
  options.depth_only = true;
  const TrackerConfig config = ReadTrackerConfigOrDefault(o.config_file);
  PrepareOutputFolder(o.run.out_dir);
  auto run = RunEvaluation(options, {TrackerMethod(config)});
  ScoreHandMasks(options, run);  // after the run: the tracker never sees a mask
  if (o.run.pictures) run.pictures = DrawRunPictures(run, options, o.run, config);
  WriteTrackOutputs(run, o.run.out_dir);
  for (const auto& s : run.methods.front().sequences) {
    const auto t = SummariseTrack(s);
    fmt::print(
        "{}: {} frames, {} lost, {} re-initialised, silhouette IoU median {:.3f} ({:.1f}% of "
        "frames >= {}){}{}, tip motion median {:.2f} mm, frame time median {:.2f} ms (p95 "
        "{:.2f})\n",
        s.name, t.frames, t.lost_frames, t.reinitialised_frames, t.iou.median,
        100 * t.iou.good_fraction, kGoodIoU, IoUText("mask", t.mask_iou),
        IoUText("visible mask", t.visible_mask_iou), t.tip_motion_mm_median, t.frame_ms_median,
        t.frame_ms_p95);
  }
  fmt::print("results written to {}\n", o.run.out_dir);
  return 0;
}

}  // namespace handtrack::eval
