// Batch runs over tracker configurations: the paper's term ablation (Fig. 6) and
// parameter sweeps (a cartesian grid, optionally one shard of it), each configuration an
// ordinary evaluation written to its own folder (summary.json, per_frame.csv, report.md),
// plus a combined table.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "eval/evaluation.h"
#include "tracker/tracker_config.h"

namespace handtrack::eval {

struct NamedConfig {
  std::string name;  // also the folder name
  TrackerConfig config;
};

// E_sim only; + E_lim + E_smo; + E_col; + E_dan (all terms) — the paper's Fig. 6 — then
// all terms minus one, for each penalty.
std::vector<NamedConfig> AblationConfigs(const TrackerConfig& base);

// The cartesian grid of `params` (key, values) over `base`, in row-major order (the last
// key varies fastest). Names are "key=value,key=value". Throws std::invalid_argument on an
// unknown key, a value that does not parse, or a point that fails TrackerConfig::Check().
std::vector<NamedConfig> SweepGrid(
    const TrackerConfig& base,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& params);

// Parses "key=v1,v2,v3".
std::pair<std::string, std::vector<std::string>> ParseSweepParam(const std::string& text);

// Slice k (1-based) of n: grid points i with i % n == k - 1. Parses "k/n".
std::vector<NamedConfig> Shard(const std::vector<NamedConfig>& grid, const std::string& shard);

// Evaluates every configuration (the tracker only) on `threads` threads, each into
// out_dir/<name>/, and returns the runs in the order given. Durable: each configuration's
// run of a sequence is saved to out_dir/<name>/sequences/<sequence>.json as soon as it is
// finished (sequence_result.h), so that a run killed midway keeps it; the same command
// run again takes the saved runs back and runs a sequence only for the configurations
// without one (not reading it at all when none lacks it). A saved run made by another
// build of the program or from other data, config or --max-frames is run again (a line
// on stderr says so).
std::vector<EvalRun> RunConfigs(const EvalOptions& options, const std::vector<NamedConfig>& configs,
                                const std::filesystem::path& out_dir, int threads);

// The combined table: writes out_dir/<stem>.md and <stem>.csv with one row per
// configuration (overall mean error, % of frames under 25 mm over all sequences' frames,
// per-sequence mean errors), read back from the configurations' summary.json files under
// the given folders (so shards run elsewhere can be merged).
void WriteCombinedTable(const std::vector<std::filesystem::path>& config_dirs,
                        const std::filesystem::path& out_dir, const std::string& stem,
                        const std::string& title);

// The configuration folders (those with a summary.json) directly under each of `dirs`,
// sorted by name, duplicates (the same name in two dirs) rejected.
std::vector<std::filesystem::path> FindConfigDirs(const std::vector<std::filesystem::path>& dirs);

// config_dirs in the order of the first grid.txt (written by sweep: the grid's point names,
// one a line) found in `dirs`; folders it does not name follow, by name. Without a
// grid.txt, as given.
std::vector<std::filesystem::path> InGridOrder(std::vector<std::filesystem::path> config_dirs,
                                               const std::vector<std::filesystem::path>& dirs);

}  // namespace handtrack::eval
