#include "eval/run_score.h"

#include <fmt/format.h>

#include <filesystem>

#include "datasets/comma_list.h"
#include "eval/hand_report.h"
#include "eval/published_results.h"
#include "eval/report.h"

namespace handtrack::eval {

int RunScoreCommand(const ScoreCommandOptions& o) {
  ScoreOptions options;
  options.data_dir = o.data_dir;
  options.pred_dir = o.pred_dir;
  options.name = o.name;
  options.sequences = datasets::SplitCommaList(o.sequences);
  options.source_dir = o.source_dir;
  options.label_axes = o.label_axes;
  options.tips_1based = o.tips_1based;
  options.pred_axes = o.pred_axes;
  PrepareOutputFolder(o.out_dir);
  auto run = ScorePredictions(options);
  for (const auto& s : run.sequences)
    for (const std::string& w : s.warnings) fmt::print(stderr, "warning: {}\n", w);
  for (const std::string& w : run.warnings) fmt::print(stderr, "warning: {}\n", w);
  ReadPublishedReferences(o.source_dir, run);
  // Writing the htrack reference itself (make htrack-dexter1): its table shows the figures
  // being written, not those of the file it replaces.
  std::error_code ec;
  const std::filesystem::path reference =
      std::filesystem::path(o.source_dir) / kHtrackReferenceFile;
  if (std::filesystem::equivalent(o.out_dir, reference.parent_path(), ec)) {
    run.htrack = nlohmann::json::object();
    run.htrack = SummaryJson(run);
  }
  WriteEvalOutputs(run, o.out_dir);
  const auto& m = run.methods.front();
  fmt::print("{}\n", MethodSummaryLine(m));
  fmt::print("results written to {}\n", o.out_dir);
  return 0;
}

}  // namespace handtrack::eval
