// `handtrack track`: the tracker on a recording without labels; fingertips, poses,
// diagnostics and pictures (track_outputs.h), a summary line per sequence.
#pragma once

#include <string>

#include "eval/run_args.h"

namespace handtrack::eval {

struct TrackCommandOptions {
  RunArgs run;
  std::string config_file;  // empty: the defaults
};

// Progress on stderr, a line per sequence on stdout; returns the exit code.
int RunTrackCommand(const TrackCommandOptions& options);

}  // namespace handtrack::eval
