#include "eval/run_real_frames.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "eval/config_io.h"
#include "eval/provenance.h"
#include "eval/real_frames.h"
#include "eval/real_frames_figure.h"
#include "eval/real_frames_report.h"

namespace handtrack::eval {

int RunRealFramesCommand(const RealFramesCommandOptions& o) {
  const auto sensors = datasets::ReadRealFrames(o.data_dir);
  const TrackerConfig base = ReadTrackerConfigOrDefault(o.config_file);
  RealFramesRun run;
  run.git_revision = GitRevision(o.source_dir);
  run.data_dir = o.data_dir;
  run.data_hash = DatasetHash(o.data_dir);
  run.config = ConfigToJson(base);
  for (const auto& sensor : sensors) {
    const TrackerConfig config = SensorConfig(sensor, base);
    if (sensor.tracker_config) {
      std::ifstream in(*sensor.tracker_config);
      run.sensor_overrides[sensor.name] = nlohmann::json::parse(in);
    }
    for (const auto& frame : sensor.frames) {
      const RealFrameScore s = TrackRealFrame(sensor, frame, config);
      fmt::print(stderr, "real-frames: {}/{}: {}{} image Gaussians, {:.0f} ms{}\n", s.sensor,
                 s.frame, s.lost ? "LOST, " : "", s.image_gaussians, s.time_ms,
                 s.mask_iou ? fmt::format(", mask IoU {:.3f}", *s.mask_iou) : std::string());
      run.frames.push_back(s);
      // With a sensor override, the base config's result too, for the report's comparison.
      if (sensor.tracker_config)
        run.base_config_frames.push_back(TrackRealFrame(sensor, frame, base));
    }
  }
  WriteRealFramesReport(run, o.out_dir);
  for (const auto& sensor : sensors) {
    WriteRealFramesFigure(std::filesystem::path(o.out_dir) / ("fig_" + sensor.name + ".png"),
                          sensor, run.frames);
  }
  fmt::print("real-frames: {} frames of {} sensors; report written to {}\n", run.frames.size(),
             sensors.size(), o.out_dir);
  return 0;
}

}  // namespace handtrack::eval
