#include "eval/batch.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "datasets/dexter_reader.h"
#include "datasets/file_io.h"
#include "eval/provenance.h"
#include "eval/published_results.h"
#include "eval/report.h"
#include "eval/sequence_result.h"
#include "eval/tracker_method.h"

namespace handtrack::eval {
namespace {

// base with the terms of an ablation's name on and the others off: "all" (every term the
// base has on), "all-<key>" (all of those but that one) or keys joined by '+'
// ("sim+lim+smo"; the keys of energy_terms.h's kEnergyTerms).
TrackerConfig WithTerms(TrackerConfig c, std::string_view name) {
  const bool all = name == "all" || name.starts_with("all-");
  std::vector<std::string_view> named;  // the keys the name lists, or leaves out of "all"
  if (name != "all") {
    for (size_t start = all ? 4 : 0; start <= name.size();) {
      const size_t plus = std::min(name.find('+', start), name.size());
      named.push_back(name.substr(start, plus - start));
      start = plus + 1;
    }
  }
  auto listed = [&](std::string_view key) {
    return std::find(named.begin(), named.end(), key) != named.end();
  };
  for (const std::string_view key : named) {
    if (TermIndex(key) == kNumEnergyTerms)
      throw std::logic_error(fmt::format("ablation {}: no term {}", name, key));
  }
  for (size_t i = 0; i < kNumEnergyTerms; ++i)
    c.objective.terms[i].on =
        all ? c.objective.terms[i].on && !listed(kEnergyTerms[i].key) : listed(kEnergyTerms[i].key);
  return c;
}

nlohmann::json ReadJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", file.string()));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
  }
}

// The share of all frames with a recovery attempt, from a summary's "overall"; nullopt
// when it does not give the frame counts.
std::optional<double> RecoveryTriedPercent(const nlohmann::json& overall) {
  if (!overall.contains("frame_ms_recovery_tried") ||
      !overall.contains("frame_ms_no_recovery_attempt"))
    return std::nullopt;
  const double tried = overall["frame_ms_recovery_tried"].value("frames", 0.0);
  const double others = overall["frame_ms_no_recovery_attempt"].value("frames", 0.0);
  if (!(tried + others > 0)) return std::nullopt;
  return 100 * tried / (tried + others);
}

// Both hands of a two-hand summary (its "hands" object, report.cc, with a right and a left
// entry), or null: then the only hand's (or of two, the right one's) are the plain keys.
const nlohmann::json* BothHands(const nlohmann::json& scored) {
  if (!scored.contains("hands")) return nullptr;
  const nlohmann::json& hands = scored.at("hands");
  return hands.contains("right") && hands.contains("left") ? &hands : nullptr;
}

// A summary's "overall" or one sequence's: its mean error, of two hands the mean of both
// hands' (the plain mean_error_mm is the right hand's alone there).
double TableMeanErrorMm(const nlohmann::json& scored) {
  if (const nlohmann::json* hands = BothHands(scored))
    return 0.5 * (hands->at("right").at("mean_error_mm").get<double>() +
                  hands->at("left").at("mean_error_mm").get<double>());
  return scored.at("mean_error_mm").get<double>();
}

// One sequence's frames scored and its share of them under 25 mm (%); of two hands, over
// both hands' frames.
std::pair<double, double> TableFramesAndPctBelow25(const nlohmann::json& seq) {
  auto of = [](const nlohmann::json& s) {
    return std::pair{s.at("valid_frames").get<double>(),
                     s.at("pct_below_mm").at("25").get<double>()};
  };
  const nlohmann::json* hands = BothHands(seq);
  if (!hands) return of(seq);
  const auto [right_frames, right_pct] = of(hands->at("right"));
  const auto [left_frames, left_pct] = of(hands->at("left"));
  const double frames = right_frames + left_frames;
  return {frames, frames > 0 ? (right_frames * right_pct + left_frames * left_pct) / frames : 0};
}

}  // namespace

std::vector<NamedConfig> AblationConfigs(const TrackerConfig& base) {
  std::vector<std::string> names = {"sim", "sim+lim+smo", "sim+lim+smo+col", "all"};
  for (const EnergyTerm& term : kEnergyTerms)
    if (term.key != "sim" && base.objective.term(term.key).on)
      names.push_back(fmt::format("all-{}", term.key));
  std::vector<NamedConfig> configs;
  for (const std::string& name : names) configs.push_back({name, WithTerms(base, name)});
  return configs;
}

std::pair<std::string, std::vector<std::string>> ParseSweepParam(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw std::invalid_argument(fmt::format("--param '{}': expected KEY=v1,v2,...", text));
  }
  std::vector<std::string> values;
  size_t start = eq + 1;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string v =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (v.empty()) throw std::invalid_argument(fmt::format("--param '{}': empty value", text));
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return {text.substr(0, eq), values};
}

std::vector<NamedConfig> SweepGrid(
    const TrackerConfig& base,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& params) {
  std::vector<NamedConfig> grid = {{"", base}};
  for (const auto& [key, values] : params) {
    std::vector<NamedConfig> next;
    for (const NamedConfig& point : grid) {
      for (const std::string& value : values) {
        NamedConfig p = point;
        if (!SetConfigField(p.config, key, value))
          throw std::invalid_argument(fmt::format("--param: unknown config key '{}'", key));
        p.name += (p.name.empty() ? "" : ",") + key + "=" + value;
        next.push_back(std::move(p));
      }
    }
    grid = std::move(next);
  }
  for (const NamedConfig& p : grid) {
    if (auto e = p.config.Check())
      throw std::invalid_argument(fmt::format("grid point {}: {}", p.name, *e));
  }
  return grid;
}

std::vector<NamedConfig> Shard(const std::vector<NamedConfig>& grid, const std::string& shard) {
  int k = 0, n = 0;
  char slash = 0;
  std::istringstream in(shard);
  if (!(in >> k >> slash >> n) || slash != '/' || !in.eof() || n < 1 || k < 1 || k > n) {
    throw std::invalid_argument(fmt::format("--shard '{}': expected K/N with 1 <= K <= N", shard));
  }
  std::vector<NamedConfig> out;
  for (size_t i = 0; i < grid.size(); ++i) {
    if (static_cast<int>(i % n) == k - 1) out.push_back(grid[i]);
  }
  return out;
}

std::vector<EvalRun> RunConfigs(const EvalOptions& options, const std::vector<NamedConfig>& configs,
                                const std::filesystem::path& out_dir, int threads) {
  // One evaluation with every configuration as a method: each frame is decoded once for
  // all of them.
  EvalOptions all = options;
  all.threads = threads;
  if (all.sequences.empty()) all.sequences = datasets::ListSequences(options.data_dir);
  std::vector<Method> methods;
  for (const NamedConfig& c : configs) methods.push_back(TrackerMethod(c.config, c.name));

  // Durable: each configuration's run of a sequence is saved as soon as it is finished,
  // and a run of the same command takes back the saved ones that the same program made
  // from the same data and config; the others are run (again).
  all.dataset_hash = DatasetHash(options.data_dir);
  const std::string program = ProgramHash(), git = GitRevision(options.source_dir);
  std::vector<ResultOrigin> origins;
  all.finished.resize(configs.size());
  int resumed = 0, stale = 0;
  std::string stale_example;
  for (size_t k = 0; k < configs.size(); ++k) {
    origins.push_back({methods[k].config, all.dataset_hash, program, git, options.read});
    const std::filesystem::path config_dir = out_dir / configs[k].name;
    std::filesystem::create_directories(config_dir / "sequences");
    datasets::RemoveStaleTemporaryFiles(config_dir / "sequences");
    for (const std::string& name : all.sequences) {
      const std::filesystem::path file = SequenceResultFile(config_dir, name);
      if (!std::filesystem::exists(file)) continue;
      SavedResult saved = ReadSequenceResult(file, origins[k]);
      if (saved.run) {
        all.finished[k].emplace(name, std::move(*saved.run));
        ++resumed;
      } else if (stale++ == 0) {
        stale_example = fmt::format("{}: {}", file.string(), saved.mismatch);
      }
    }
  }
  const size_t total = configs.size() * all.sequences.size();
  if (resumed > 0)
    fmt::print(stderr,
               "resumed {} of {} (configuration, sequence) results saved in {}; {} to run\n",
               resumed, total, out_dir.string(), total - resumed);
  if (stale > 0)
    fmt::print(stderr, "{} saved result(s) not of this run, run again; e.g. {}\n", stale,
               stale_example);
  all.on_finished = [&](size_t k, const SequenceInfo& sequence, const SequenceRun& run) {
    WriteSequenceResult(SequenceResultFile(out_dir / configs[k].name, run.name), origins[k],
                        sequence, run);
  };
  EvalRun together = RunEvaluation(all, methods);
  ReadPublishedReferences(options.source_dir, together);
  std::vector<MethodRun> method_runs = std::move(together.methods);
  together.methods.clear();
  std::vector<EvalRun> runs;
  for (MethodRun& m : method_runs) {
    EvalRun run = together;
    run.methods.push_back(std::move(m));
    const std::filesystem::path method_dir = out_dir / run.methods.front().name;
    WriteEvalOutputs(run, method_dir);
    // Of both hands on a two-hand set, as in the sweep's table.
    fmt::print(stderr, "[{}] mean fingertip error {:.2f} mm\n", run.methods.front().name,
               TableMeanErrorMm(ReadJson(method_dir / "summary.json").at("overall")));
    runs.push_back(std::move(run));
  }
  return runs;
}

std::vector<std::filesystem::path> FindConfigDirs(const std::vector<std::filesystem::path>& dirs) {
  std::map<std::string, std::filesystem::path> found;
  for (const auto& dir : dirs) {
    if (!std::filesystem::is_directory(dir))
      throw std::runtime_error(fmt::format("{}: not a folder", dir.string()));
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (!e.is_directory() || !std::filesystem::exists(e.path() / "summary.json")) continue;
      const std::string name = e.path().filename().string();
      if (found.count(name)) {
        throw std::runtime_error(fmt::format("configuration {} is in both {} and {}", name,
                                             found[name].string(), e.path().string()));
      }
      found[name] = e.path();
    }
  }
  std::vector<std::filesystem::path> out;
  for (const auto& [name, path] : found) out.push_back(path);
  return out;
}

void WriteCombinedTable(const std::vector<std::filesystem::path>& config_dirs,
                        const std::filesystem::path& out_dir, const std::string& stem,
                        const std::string& title) {
  std::vector<std::pair<std::string, nlohmann::json>> rows;
  std::set<std::string> sequences;
  for (const auto& dir : config_dirs) {
    const nlohmann::json s = ReadJson(dir / "summary.json");
    rows.emplace_back(dir.filename().string(), s);
    for (const auto& [name, _] : s.at("sequences").items()) sequences.insert(name);
  }
  std::filesystem::create_directories(out_dir);
  std::ostringstream md, csv;
  // CSV columns: config; mean_error_mm (mean over sequences); pct_below_25mm (over all
  // frames of all sequences); pct_recovery_tried (of all frames, empty when the summary
  // does not say); then per sequence <seq>_mean_error_mm and <seq>_pct_below_25mm. Of a
  // sequence that labels two hands, both hands' (TableMeanErrorMm).
  md << "# " << title
     << "\n\nPer cell: mean fingertip error (mm) / % of frames under 25 mm; of a sequence with "
        "two hands, of both (the mean of the two hands' errors, the share of both hands' "
        "frames). Recovery tried: the share of all frames where the tracker tried to "
        "recover.\n\n| config | mean | <25 mm | recovery tried |";
  csv << "config,mean_error_mm,pct_below_25mm,pct_recovery_tried";
  for (const std::string& s : sequences)
    md << " " << s << " |", csv << "," << s << "_mean_error_mm," << s << "_pct_below_25mm";
  md << "\n|---|---:|---:|---:|";
  for (size_t i = 0; i < sequences.size(); ++i) md << "---:|";
  md << "\n";
  csv << "\n";
  for (const auto& [name, s] : rows) {
    double below = 0, frames = 0;
    for (const auto& [_, seq] : s.at("sequences").items()) {
      const auto [n, pct_below] = TableFramesAndPctBelow25(seq);
      below += pct_below * n, frames += n;
    }
    const double pct = frames > 0 ? below / frames : 0;
    const double mean = TableMeanErrorMm(s.at("overall"));
    const std::optional<double> tried = RecoveryTriedPercent(s.at("overall"));
    md << fmt::format("| {} | {:.2f} | {:.1f}% | {} |", name, mean, pct,
                      tried ? fmt::format("{:.1f}%", *tried) : "-");
    csv << fmt::format("\"{}\",{:.4f},{:.2f},{}", name, mean, pct,
                       tried ? fmt::format("{:.2f}", *tried) : "");
    for (const std::string& seq_name : sequences) {
      if (!s.at("sequences").contains(seq_name)) {
        md << " |", csv << ",,";
        continue;
      }
      const nlohmann::json& seq = s.at("sequences").at(seq_name);
      const double e = TableMeanErrorMm(seq), p = TableFramesAndPctBelow25(seq).second;
      md << fmt::format(" {:.1f} / {:.0f}% |", e, p);
      csv << fmt::format(",{:.4f},{:.2f}", e, p);
    }
    md << "\n";
    csv << "\n";
  }
  if (!rows.empty()) {
    const nlohmann::json& first = rows.front().second;
    const std::string role = first.value("dataset_role", "");
    md << fmt::format("\nDataset `{}` ({}{}), code `{}`.\n", first.value("dataset", ""),
                      first.value("dataset_hash", ""), role.empty() ? "" : ", " + role + " set",
                      first.value("git", ""));
  }
  datasets::WriteFileAtomically(out_dir / (stem + ".md"), md.str());
  datasets::WriteFileAtomically(out_dir / (stem + ".csv"), csv.str());
}

std::vector<std::filesystem::path> InGridOrder(std::vector<std::filesystem::path> config_dirs,
                                               const std::vector<std::filesystem::path>& dirs) {
  for (const auto& dir : dirs) {
    if (!std::filesystem::exists(dir / "grid.txt")) continue;
    std::map<std::string, size_t> rank;
    std::istringstream lines(datasets::ReadWholeFile(dir / "grid.txt"));
    for (std::string name; std::getline(lines, name);) rank.emplace(name, rank.size());
    auto key = [&](const std::filesystem::path& p) {
      const auto it = rank.find(p.filename().string());
      return std::pair{it == rank.end() ? rank.size() : it->second, p.filename().string()};
    };
    std::stable_sort(config_dirs.begin(), config_dirs.end(),
                     [&](const auto& a, const auto& b) { return key(a) < key(b); });
    break;
  }
  return config_dirs;
}

}  // namespace handtrack::eval
