// `handtrack eval`: the tracker configs and the registered methods (method_list.h) on a
// labelled dataset, scored, with the published references, written to the output folder.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "datasets/label_axes.h"
#include "eval/run_args.h"

namespace handtrack::eval {

struct EvalCommandOptions {
  RunArgs run;
  std::optional<datasets::LabelAxes> label_axes;  // override of the labels' axes
  // The first is the primary "tracker" (none: the defaults); further ones add rows.
  std::vector<std::string> config_files;
  bool write_predictions = false;  // OUT/predictions/<method>/<sequence>.txt
};

// Progress on stderr, a line per method on stdout; returns the exit code.
int RunEvalCommand(const EvalCommandOptions& options);

}  // namespace handtrack::eval
