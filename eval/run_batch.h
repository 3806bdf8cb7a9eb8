// `handtrack ablate`, `sweep` and `merge`: many tracker configurations, one evaluation
// each (batch.h), and their combined table.
#pragma once

#include <string>
#include <vector>

namespace handtrack::eval {

struct BatchCommandOptions {
  std::string data_dir, out_dir;
  std::string sequences;    // comma-separated; empty = all
  std::string config_file;  // the base config; empty: the defaults
  int threads = 0;          // sequences at once, each with all configurations
  int max_frames = -1;
  std::string source_dir;  // source tree, for the git revision
};

// The progressive and leave-one-out configurations, plus order.txt for the plot.
int RunAblateCommand(const BatchCommandOptions& options);

struct SweepCommandOptions {
  BatchCommandOptions batch;
  std::vector<std::string> params;  // KEY=v1,v2,...
  std::string shard;                // K/N; empty = the whole grid
};

int RunSweepCommand(const SweepCommandOptions& options);

struct MergeCommandOptions {
  std::vector<std::string> dirs;  // sweep output folders
  std::string out_dir;            // empty: the first folder
};

int RunMergeCommand(const MergeCommandOptions& options);

}  // namespace handtrack::eval
