#include "eval/run_eval.h"

#include <fmt/format.h>

#include "eval/config_io.h"
#include "eval/hand_report.h"
#include "eval/method_list.h"
#include "eval/published_results.h"
#include "eval/report.h"
#include "eval/write_predictions.h"

namespace handtrack::eval {

int RunEvalCommand(const EvalCommandOptions& o) {
  EvalOptions options = MakeEvalOptions(o.run);
  options.read.label_axes = o.label_axes;
  const TrackerConfig config =
      ReadTrackerConfigOrDefault(o.config_files.empty() ? std::string() : o.config_files.front());
  // Before the run: an unwritable output folder fails at once.
  PrepareOutputFolder(o.run.out_dir);
  auto run = RunEvaluation(options, EvalMethods(config, o.config_files));
  ReadPublishedReferences(o.run.source_dir, run);
  if (o.run.pictures) run.pictures = DrawRunPictures(run, options, o.run, config);
  WriteEvalOutputs(run, o.run.out_dir);
  if (o.write_predictions) WritePredictions(run, o.run.out_dir);
  for (const auto& m : run.methods) {
    fmt::print("{}\n", MethodSummaryLine(m));
  }
  fmt::print("results written to {}\n", o.run.out_dir);
  return 0;
}

}  // namespace handtrack::eval
