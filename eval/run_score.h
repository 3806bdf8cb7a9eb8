// `handtrack score`: predictions written by another program, scored against a dataset's
// labels (score.h), with the published references, written to the output folder.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "datasets/label_axes.h"
#include "eval/score.h"

namespace handtrack::eval {

// The fields of ScoreOptions as the command line gives them (see score.h).
struct ScoreCommandOptions {
  std::string data_dir, pred_dir, out_dir;
  std::string name;       // empty: the pred folder's name
  std::string sequences;  // comma-separated; empty = all
  std::array<int, 5> tips_1based = kDefaultTipJoints;
  datasets::LabelAxes pred_axes = datasets::LabelAxes::kAsIs;
  std::optional<datasets::LabelAxes> label_axes;
  std::string source_dir;  // source tree: the git revision and the published results
};

// Warnings on stderr, the method's line on stdout; returns the exit code.
int RunScoreCommand(const ScoreCommandOptions& options);

}  // namespace handtrack::eval
