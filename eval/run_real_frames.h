// `handtrack real-frames`: single real frames of other sensors, tracked from the rest
// pose with each sensor's config, scored and reported (real_frames_report.h), a figure
// per sensor.
#pragma once

#include <string>

namespace handtrack::eval {

struct RealFramesCommandOptions {
  std::string data_dir, out_dir;
  std::string config_file;  // the base config, each sensor's tracker.json applied over it
  std::string source_dir;   // source tree, for the git revision
};

// A line per frame on stderr, a summary on stdout; returns the exit code.
int RunRealFramesCommand(const RealFramesCommandOptions& options);

}  // namespace handtrack::eval
