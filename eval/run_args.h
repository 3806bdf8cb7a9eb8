// What `handtrack eval` and `handtrack track` share: where to read and write, which
// frames, how many threads, whether to draw the pictures.
#pragma once

#include <string>
#include <vector>

#include "eval/evaluation.h"
#include "eval/pictures.h"
#include "tracker/tracker_config.h"

namespace handtrack::eval {

struct RunArgs {
  std::string data_dir;
  std::string out_dir;
  std::string sequences;   // comma-separated; empty = all
  int max_frames = -1;     // -1 = every frame
  int threads = 0;         // 0 = all cores
  bool pictures = true;    // galleries and animations (pictures/)
  std::string source_dir;  // source tree, for the git revision and the published results
};

EvalOptions MakeEvalOptions(const RunArgs& args);

// Draws the run's pictures with the primary config's depth range, timing on stderr.
std::vector<SequencePictures> DrawRunPictures(const EvalRun& run, const EvalOptions& options,
                                              const RunArgs& args, const TrackerConfig& config);

}  // namespace handtrack::eval
