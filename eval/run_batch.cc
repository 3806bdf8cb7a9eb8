#include "eval/run_batch.h"

#include <fmt/format.h>

#include <filesystem>

#include "datasets/comma_list.h"
#include "datasets/file_io.h"
#include "eval/batch.h"
#include "eval/config_io.h"
#include "eval/report.h"

namespace handtrack::eval {
namespace {

// Threads are RunConfigs' own argument, not the evaluation's.
EvalOptions BatchEvalOptions(const BatchCommandOptions& o) {
  EvalOptions options;
  options.data_dir = o.data_dir;
  options.sequences = datasets::SplitCommaList(o.sequences);
  options.source_dir = o.source_dir;
  options.read.max_frames = o.max_frames;
  return options;
}

}  // namespace

int RunAblateCommand(const BatchCommandOptions& o) {
  const auto configs = AblationConfigs(ReadTrackerConfigOrDefault(o.config_file));
  PrepareOutputFolder(o.out_dir);
  RunConfigs(BatchEvalOptions(o), configs, o.out_dir, o.threads);
  // order.txt: the paper's Fig. 6 lines (the progressive configurations), for the plot.
  std::string order;
  std::vector<std::filesystem::path> dirs;
  for (const auto& c : configs) {
    if (c.name.rfind("all-", 0) != 0) order += c.name + "\n";
    dirs.push_back(std::filesystem::path(o.out_dir) / c.name);
  }
  datasets::WriteFileAtomically(std::filesystem::path(o.out_dir) / "order.txt", order);
  WriteCombinedTable(dirs, o.out_dir, "ablation", "Term ablation");
  fmt::print("ablation written to {}\n", o.out_dir);
  return 0;
}

int RunSweepCommand(const SweepCommandOptions& o) {
  const BatchCommandOptions& b = o.batch;
  std::vector<std::pair<std::string, std::vector<std::string>>> grid_params;
  for (const std::string& p : o.params) grid_params.push_back(ParseSweepParam(p));
  auto grid = SweepGrid(ReadTrackerConfigOrDefault(b.config_file), grid_params);
  const size_t total = grid.size();
  PrepareOutputFolder(b.out_dir);
  // grid.txt: every point of the whole grid in its order, so that `merge` of the shards
  // lists them as the unsharded sweep does.
  std::string names;
  for (const auto& p : grid) names += p.name + "\n";
  datasets::WriteFileAtomically(std::filesystem::path(b.out_dir) / "grid.txt", names);
  if (!o.shard.empty()) grid = Shard(grid, o.shard);
  fmt::print(stderr, "sweep: {} of {} grid points{}\n", grid.size(), total,
             o.shard.empty() ? "" : " (shard " + o.shard + ")");
  RunConfigs(BatchEvalOptions(b), grid, b.out_dir, b.threads);
  std::vector<std::filesystem::path> dirs;
  for (const auto& p : grid) dirs.push_back(std::filesystem::path(b.out_dir) / p.name);
  WriteCombinedTable(dirs, b.out_dir, "sweep", "Sweep");
  fmt::print("sweep written to {}\n", b.out_dir);
  return 0;
}

int RunMergeCommand(const MergeCommandOptions& o) {
  std::vector<std::filesystem::path> paths(o.dirs.begin(), o.dirs.end());
  const auto configs = InGridOrder(FindConfigDirs(paths), paths);
  const std::filesystem::path target =
      o.out_dir.empty() ? paths.front() : std::filesystem::path(o.out_dir);
  PrepareOutputFolder(target);
  WriteCombinedTable(configs, target, "sweep", "Sweep (merged)");
  fmt::print("merged {} configurations into {}\n", configs.size(), (target / "sweep.md").string());
  return 0;
}

}  // namespace handtrack::eval
