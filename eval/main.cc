// handtrack: the command-line program. Thin: parses arguments and calls the libraries.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>

#include "datasets/label_axes.h"
#include "datasets/synth/synth_dev.h"
#include "datasets/synth/synth_dexter.h"
#include "eval/baseline.h"
#include "eval/batch.h"
#include "eval/config_io.h"
#include "eval/evaluation.h"
#include "eval/pictures.h"
#include "eval/provenance.h"
#include "eval/published_results.h"
#include "eval/real_frames.h"
#include "eval/real_frames_figure.h"
#include "eval/real_frames_report.h"
#include "eval/regression.h"
#include "eval/report.h"
#include "eval/score.h"
#include "eval/track_outputs.h"
#include "eval/tracker_method.h"
#include "eval/write_predictions.h"

namespace {

std::vector<std::string> SplitCommas(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t end = s.find(',', start);
    const std::string item =
        s.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!item.empty()) out.push_back(item);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

std::optional<handtrack::datasets::LabelAxes> LabelAxesOption(const std::string& option,
                                                              const std::string& value) {
  if (value.empty()) return std::nullopt;
  const auto axes = handtrack::datasets::ParseLabelAxes(value);
  if (!axes) throw CLI::ValidationError(option, "must be one of as-is, neg-x, neg-y, neg-xy");
  return axes;
}

int RunSynth(const std::string& out, uint64_t seed, int subject, const std::string& annotations,
             const std::string& sequences, int max_frames) {
  handtrack::datasets::SynthOptions options;
  options.out_dir = out;
  options.seed = seed;
  options.subject = subject;
  options.annotations_dir = annotations;
  options.sequences = SplitCommas(sequences);
  options.max_frames = max_frames;
  const auto report = handtrack::datasets::GenerateSynthDexter(
      options, [](const std::string& line) { fmt::print(stderr, "{}\n", line); });
  int frames = 0;
  for (const auto& s : report.sequences) frames += s.frames;
  fmt::print("synth: wrote {} frames of {} sequences to {} in {:.1f} s\n", frames,
             report.sequences.size(), out, report.seconds);
  return 0;
}

int RunSynthDev(const std::string& out, uint64_t seed, int max_frames) {
  handtrack::datasets::SynthDevOptions options;
  options.out_dir = out;
  options.seed = seed;
  options.max_frames = max_frames;
  const auto start = std::chrono::steady_clock::now();
  const int frames = handtrack::datasets::GenerateSynthDev(
      options, [](const std::string& line) { fmt::print(stderr, "{}\n", line); });
  fmt::print("synth: wrote the development set, {} frames, to {} in {:.1f} s\n", frames, out,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}

// The pictures of a run (galleries, animations), drawn with the primary config's range.
handtrack::eval::PictureOptions Pictures(const handtrack::TrackerConfig& config, int threads) {
  handtrack::eval::PictureOptions pictures;
  pictures.near_mm = config.preprocess.near_mm;
  pictures.far_mm = config.preprocess.far_mm;
  pictures.threads = threads;
  return pictures;
}

std::vector<handtrack::eval::SequencePictures> DrawPictures(
    const handtrack::eval::EvalRun& run, const handtrack::eval::EvalOptions& options,
    const std::string& out, const handtrack::TrackerConfig& config, int threads) {
  const auto start = std::chrono::steady_clock::now();
  auto pictures = handtrack::eval::WritePictures(run, options, out, Pictures(config, threads));
  fmt::print(stderr, "pictures: {} sequences drawn into {}/pictures in {:.1f} s\n", pictures.size(),
             out, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return pictures;
}

int RunEval(const std::string& data, const std::string& out, const std::string& sequences,
            const std::string& label_axes, int max_frames, int threads,
            const std::vector<std::string>& config_files, bool write_predictions,
            bool pictures) {
  handtrack::eval::EvalOptions options;
  options.data_dir = data;
  options.sequences = SplitCommas(sequences);
  options.source_dir = HT_SOURCE_DIR;
  options.read.max_frames = max_frames;
  options.threads = threads;
  options.read.label_axes = LabelAxesOption("--label-axes", label_axes);
  // The first config is the primary "tracker" (default: the paper's settings); further
  // ones are extra rows named after their files; the baseline comes last.
  const handtrack::TrackerConfig config =
      config_files.empty() ? handtrack::TrackerConfig{}
                           : handtrack::eval::ReadTrackerConfig(config_files.front());
  handtrack::eval::PrepareOutputFolder(out);
  std::vector<handtrack::eval::Method> methods = {handtrack::eval::TrackerMethod(config)};
  for (size_t i = 1; i < config_files.size(); ++i) {
    methods.push_back(
        handtrack::eval::TrackerMethod(handtrack::eval::ReadTrackerConfig(config_files[i]),
                                       std::filesystem::path(config_files[i]).stem().string()));
  }
  methods.push_back(
      handtrack::eval::RestPoseBaseline(config.preprocess.near_mm, config.preprocess.far_mm));
  auto run = handtrack::eval::RunEvaluation(options, methods);
  handtrack::eval::ReadPublishedReferences(HT_SOURCE_DIR, run);
  if (pictures) run.pictures = DrawPictures(run, options, out, config, threads);
  handtrack::eval::WriteEvalOutputs(run, out);
  if (write_predictions) handtrack::eval::WritePredictions(run, out);
  for (const auto& m : run.methods) {
    fmt::print("{}: mean fingertip error {:.2f} mm over {} sequences ({:.2f} mm over all frames)\n",
               m.name, m.overall.mean_error_mm, m.sequences.size(),
               m.overall.mean_error_mm_all_frames);
  }
  fmt::print("results written to {}\n", out);
  return 0;
}

// Predictions written by another program, scored against a dataset's labels.
struct ScoreArgs {
  std::string data, pred, out, name, tips = "1,2,3,4,5", pred_axes = "as-is", label_axes, sequences;
};

int RunScore(const ScoreArgs& a) {
  handtrack::eval::ScoreOptions options;
  options.data_dir = a.data;
  options.pred_dir = a.pred;
  options.name = a.name;
  options.sequences = SplitCommas(a.sequences);
  options.source_dir = HT_SOURCE_DIR;
  options.label_axes = LabelAxesOption("--label-axes", a.label_axes);
  const auto tips = handtrack::eval::ParseTipJoints(a.tips);
  if (!tips)
    throw CLI::ValidationError("--tips", "expected five joint numbers >= 1, e.g. 8,24,20,16,12");
  options.tips_1based = *tips;
  options.pred_axes = *LabelAxesOption("--pred-axes", a.pred_axes);
  handtrack::eval::PrepareOutputFolder(a.out);
  auto run = handtrack::eval::ScorePredictions(options);
  for (const auto& s : run.sequences)
    for (const std::string& w : s.warnings) fmt::print(stderr, "warning: {}\n", w);
  for (const std::string& w : run.warnings) fmt::print(stderr, "warning: {}\n", w);
  handtrack::eval::ReadPublishedReferences(HT_SOURCE_DIR, run);
  // Writing the htrack reference itself (make htrack-dexter1): its table shows the figures
  // being written, not those of the file it replaces.
  std::error_code ec;
  const std::filesystem::path reference =
      std::filesystem::path(HT_SOURCE_DIR) / handtrack::eval::kHtrackReferenceFile;
  if (std::filesystem::equivalent(a.out, reference.parent_path(), ec)) {
    run.htrack = nlohmann::json::object();
    run.htrack = handtrack::eval::SummaryJson(run);
  }
  handtrack::eval::WriteEvalOutputs(run, a.out);
  const auto& m = run.methods.front();
  fmt::print("{}: mean fingertip error {:.2f} mm over {} sequences ({:.2f} mm over all frames)\n",
             m.name, m.overall.mean_error_mm, m.sequences.size(),
             m.overall.mean_error_mm_all_frames);
  fmt::print("results written to {}\n", a.out);
  return 0;
}

// A recording without labels: the tracker's fingertips, poses, diagnostics and pictures.
int RunTrack(const std::string& data, const std::string& out, const std::string& sequences,
             const std::string& config_file, int max_frames, int threads, bool pictures) {
  handtrack::eval::EvalOptions options;
  options.data_dir = data;
  options.sequences = SplitCommas(sequences);
  options.source_dir = HT_SOURCE_DIR;
  options.read.max_frames = max_frames;
  options.threads = threads;
  options.depth_only = true;
  const handtrack::TrackerConfig config = config_file.empty()
                                              ? handtrack::TrackerConfig{}
                                              : handtrack::eval::ReadTrackerConfig(config_file);
  handtrack::eval::PrepareOutputFolder(out);
  auto run = handtrack::eval::RunEvaluation(options, {handtrack::eval::TrackerMethod(config)});
  if (pictures) run.pictures = DrawPictures(run, options, out, config, threads);
  handtrack::eval::WriteTrackOutputs(run, out);
  for (const auto& s : run.methods.front().sequences) {
    const auto t = handtrack::eval::SummariseTrack(s);
    fmt::print(
        "{}: {} frames, {} lost, {} re-initialised, silhouette IoU median {:.3f} ({:.1f}% of "
        "frames >= {}), frame time median {:.2f} ms (p95 {:.2f})\n",
        s.name, t.frames, t.lost_frames, t.reinitialised_frames, t.iou_median,
        100 * t.good_iou_fraction, handtrack::eval::kGoodIoU, t.frame_ms_median, t.frame_ms_p95);
  }
  fmt::print("results written to {}\n", out);
  return 0;
}

// The short accuracy regression: the tracker on the first frames of every sequence,
// checked against (or, with update, written to) the reference file.
int RunRegress(const std::string& data, const std::string& reference_file, int frames,
               bool update) {
  // Read before the run, so that a missing or broken reference fails at once.
  nlohmann::json reference;
  if (!update) {
    std::ifstream in(reference_file);
    if (!in)
      throw std::runtime_error(fmt::format("{}: cannot open the reference file", reference_file));
    reference = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (reference.is_discarded())
      throw std::runtime_error(fmt::format("{}: not valid JSON", reference_file));
  }
  handtrack::eval::EvalOptions options;
  options.data_dir = data;
  options.source_dir = HT_SOURCE_DIR;
  options.read.max_frames = frames;
  options.progress = false;
  const auto run = handtrack::eval::RunEvaluation(
      options, {handtrack::eval::TrackerMethod(handtrack::TrackerConfig{})});
  if (update) {
    std::ofstream out(reference_file);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", reference_file));
    out << handtrack::eval::RegressionReference(run, frames).dump(2) << "\n";
    fmt::print("regress: wrote the reference {}\n", reference_file);
    return 0;
  }
  const auto check = handtrack::eval::CompareWithReference(run, frames, reference);
  for (const std::string& line : check.lines) fmt::print("regress: {}\n", line);
  if (!check.passed) {
    fmt::print(stderr, "regress: FAILED against {}:\n", reference_file);
    for (const std::string& f : check.failures) fmt::print(stderr, "  {}\n", f);
    fmt::print(stderr,
               "A deliberate change updates the reference in the same commit: handtrack regress "
               "... --update\n");
    return 1;
  }
  fmt::print("regress: passed ({} frames per sequence)\n", frames);
  return 0;
}

struct BatchArgs {
  std::string data, out, sequences, config_file;
  int threads = 0, max_frames = -1;
};

void AddBatchOptions(CLI::App* app, BatchArgs& a) {
  app->add_option("--data", a.data, "Dataset root")->required()->check(CLI::ExistingDirectory);
  app->add_option("--out", a.out, "Output folder")->required();
  app->add_option("--sequences", a.sequences, "Comma-separated sequence names (default: all)");
  app->add_option("--config", a.config_file, "Base tracker config (JSON)")
      ->check(CLI::ExistingFile);
  app->add_option("--threads", a.threads,
                  "Threads (0 = all cores): sequences at once, each with all configurations")
      ->capture_default_str();
  app->add_option("--max-frames", a.max_frames, "Only the first N frames of each sequence");
}

handtrack::eval::EvalOptions BatchEvalOptions(const BatchArgs& a) {
  handtrack::eval::EvalOptions options;
  options.data_dir = a.data;
  options.sequences = SplitCommas(a.sequences);
  options.source_dir = HT_SOURCE_DIR;
  options.read.max_frames = a.max_frames;
  return options;
}

handtrack::TrackerConfig BaseConfig(const BatchArgs& a) {
  return a.config_file.empty() ? handtrack::TrackerConfig{}
                               : handtrack::eval::ReadTrackerConfig(a.config_file);
}

int RunAblate(const BatchArgs& a) {
  const auto configs = handtrack::eval::AblationConfigs(BaseConfig(a));
  handtrack::eval::PrepareOutputFolder(a.out);
  handtrack::eval::RunConfigs(BatchEvalOptions(a), configs, a.out, a.threads);
  // order.txt: the paper's Fig. 6 lines (the progressive configurations), for the plot.
  std::ofstream order(std::filesystem::path(a.out) / "order.txt");
  std::vector<std::filesystem::path> dirs;
  for (const auto& c : configs) {
    if (c.name.rfind("all-", 0) != 0) order << c.name << "\n";
    dirs.push_back(std::filesystem::path(a.out) / c.name);
  }
  handtrack::eval::WriteCombinedTable(dirs, a.out, "ablation", "Term ablation");
  fmt::print("ablation written to {}\n", a.out);
  return 0;
}

int RunSweep(const BatchArgs& a, const std::vector<std::string>& params, const std::string& shard) {
  std::vector<std::pair<std::string, std::vector<std::string>>> grid_params;
  for (const std::string& p : params) grid_params.push_back(handtrack::eval::ParseSweepParam(p));
  auto grid = handtrack::eval::SweepGrid(BaseConfig(a), grid_params);
  const size_t total = grid.size();
  if (!shard.empty()) grid = handtrack::eval::Shard(grid, shard);
  handtrack::eval::PrepareOutputFolder(a.out);
  fmt::print(stderr, "sweep: {} of {} grid points{}\n", grid.size(), total,
             shard.empty() ? "" : " (shard " + shard + ")");
  handtrack::eval::RunConfigs(BatchEvalOptions(a), grid, a.out, a.threads);
  std::vector<std::filesystem::path> dirs;
  for (const auto& p : grid) dirs.push_back(std::filesystem::path(a.out) / p.name);
  handtrack::eval::WriteCombinedTable(dirs, a.out, "sweep", "Sweep");
  fmt::print("sweep written to {}\n", a.out);
  return 0;
}

int RunMerge(const std::vector<std::string>& dirs, const std::string& out) {
  std::vector<std::filesystem::path> paths(dirs.begin(), dirs.end());
  const auto configs = handtrack::eval::FindConfigDirs(paths);
  const std::filesystem::path target = out.empty() ? paths.front() : std::filesystem::path(out);
  handtrack::eval::PrepareOutputFolder(target);
  handtrack::eval::WriteCombinedTable(configs, target, "sweep", "Sweep (merged)");
  fmt::print("merged {} configurations into {}\n", configs.size(), (target / "sweep.md").string());
  return 0;
}

// Single real frames of other sensors: tracked from the rest pose, scored, reported.
int RunRealFrames(const std::string& data, const std::string& out, const std::string& config_file) {
  namespace ev = handtrack::eval;
  const auto sensors = handtrack::datasets::ReadRealFrames(data);
  const handtrack::TrackerConfig base =
      config_file.empty() ? handtrack::TrackerConfig{} : ev::ReadTrackerConfig(config_file);
  ev::RealFramesRun run;
  run.git_revision = ev::GitRevision(HT_SOURCE_DIR);
  run.data_dir = data;
  run.data_hash = ev::DatasetHash(data);
  run.config = ev::ConfigToJson(base);
  for (const auto& sensor : sensors) {
    const handtrack::TrackerConfig config = ev::SensorConfig(sensor, base);
    if (sensor.tracker_config) {
      std::ifstream in(*sensor.tracker_config);
      run.sensor_overrides[sensor.name] = nlohmann::json::parse(in);
    }
    for (const auto& frame : sensor.frames) {
      const ev::RealFrameScore s = ev::TrackRealFrame(sensor, frame, config);
      fmt::print(stderr, "real-frames: {}/{}: {}{} image Gaussians, {:.0f} ms{}\n", s.sensor,
                 s.frame, s.lost ? "LOST, " : "", s.image_gaussians, s.time_ms,
                 s.mask_iou ? fmt::format(", mask IoU {:.3f}", *s.mask_iou) : std::string());
      run.frames.push_back(s);
      if (sensor.tracker_config)
        run.base_config_frames.push_back(ev::TrackRealFrame(sensor, frame, base));
    }
  }
  ev::WriteRealFramesReport(run, out);
  for (const auto& sensor : sensors) {
    ev::WriteRealFramesFigure(std::filesystem::path(out) / ("fig_" + sensor.name + ".png"), sensor,
                              run.frames);
  }
  fmt::print("real-frames: {} frames of {} sensors; report written to {}\n", run.frames.size(),
             sensors.size(), out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"handtrack: hand tracking benchmark and evaluation harness"};
  app.require_subcommand(1);

  std::string synth_out, annotations = HT_ANNOTATIONS_DIR, synth_sequences;
  uint64_t seed = 1;
  int synth_frames = -1, synth_subject = 0;
  bool synth_dev = false;
  CLI::App* synth = app.add_subcommand(
      "synth", "Write the synthetic test set (synthdexter) or, with --dev, the development set");
  synth->add_option("--out", synth_out, "Output folder")->required();
  synth->add_option("--seed", seed, "Noise seed")->capture_default_str();
  synth
      ->add_option("--subject", synth_subject,
                   "Subject K: 0 = the default subject of synthdexter, K >= 1 drawn from a "
                   "seeded distribution of adult hands")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  synth->add_option("--annotations", annotations, "Folder of Dexter 1 label files <seq>.txt")
      ->capture_default_str()
      ->check(CLI::ExistingDirectory);
  synth->add_flag("--dev", synth_dev,
                  "Write the development set (synthdev: subjects 1-6, procedural motion) instead "
                  "of synthdexter");
  synth->add_option("--sequences", synth_sequences, "Comma-separated subset (default: all 7)");
  synth->add_option("--max-frames", synth_frames, "Only the first N frames of each sequence");

  std::string data, out, sequences, label_axes;
  std::vector<std::string> config_files;
  int max_frames = -1;
  CLI::App* eval = app.add_subcommand("eval", "Evaluate on a dataset in the Dexter 1 layout");
  eval->add_option("--data", data, "Dataset root")->required()->check(CLI::ExistingDirectory);
  eval->add_option("--out", out, "Output folder")->required();
  eval->add_option("--sequences", sequences, "Comma-separated sequence names (default: all)");
  eval->add_option("--label-axes", label_axes,
                   "Override the label axes: as-is, neg-x, neg-y, neg-xy");
  eval->add_option("--max-frames", max_frames, "Only the first N frames of each sequence");
  int eval_threads = 0;
  eval->add_option("--threads", eval_threads, "Threads (0 = all cores): sequences at once")
      ->check(CLI::NonNegativeNumber);
  eval->add_option("--config", config_files,
                   "Tracker config (JSON), default the paper's settings; repeat to add rows named "
                   "after the files")
      ->check(CLI::ExistingFile);
  bool write_predictions = false;
  eval->add_flag("--write-predictions", write_predictions,
                 "Also write each method's fingertips to OUT/predictions/<method>/<sequence>.txt "
                 "(the format handtrack score reads)");

  ScoreArgs score_args;
  CLI::App* score = app.add_subcommand(
      "score", "Score predictions written by another program against a dataset's labels");
  score
      ->add_option("--data", score_args.data,
                   "Labels: a dataset root (<seq>/annotations/Pos3D.txt, depth optional) or a "
                   "folder of <seq>.txt label files")
      ->required()
      ->check(CLI::ExistingDirectory);
  score
      ->add_option("--pred", score_args.pred,
                   "Predictions: <pred>/<sequence>.txt, a line per frame, x y z per joint (mm)")
      ->required()
      ->check(CLI::ExistingDirectory);
  score->add_option("--out", score_args.out, "Output folder")->required();
  score->add_option("--name", score_args.name, "Method name (default: the --pred folder's name)");
  score
      ->add_option("--tips", score_args.tips,
                   "1-based joints of the thumb, index, middle, ring and little fingertip")
      ->capture_default_str();
  score
      ->add_option("--pred-axes", score_args.pred_axes,
                   "Axes of the predictions relative to the labels: as-is, neg-x, neg-y, neg-xy")
      ->capture_default_str();
  score->add_option("--label-axes", score_args.label_axes,
                    "Axes of the labels when there is no depth to check them (default as-is)");
  score->add_option("--sequences", score_args.sequences,
                    "Comma-separated sequence names (default: all)");

  bool eval_no_pictures = false;
  eval->add_flag("--no-pictures", eval_no_pictures,
                 "Skip the galleries and animations (pictures/)");

  std::string track_data, track_out, track_sequences, track_config;
  int track_frames = -1, track_threads = 0;
  bool track_no_pictures = false;
  CLI::App* track = app.add_subcommand(
      "track",
      "Run the tracker on a recording without labels (the Dexter 1 layout, or a folder of depth "
      "PNGs and a camera.json): fingertips, poses, diagnostics, pictures");
  track->add_option("--data", track_data, "Recording root")
      ->required()
      ->check(CLI::ExistingDirectory);
  track->add_option("--out", track_out, "Output folder")->required();
  track->add_option("--sequences", track_sequences,
                    "Comma-separated sequence names (default: all)");
  track->add_option("--config", track_config, "Tracker config (JSON), default the paper's settings")
      ->check(CLI::ExistingFile);
  track->add_option("--max-frames", track_frames, "Only the first N frames of each sequence");
  track->add_option("--threads", track_threads, "Threads (0 = all cores): sequences at once")
      ->check(CLI::NonNegativeNumber);
  track->add_flag("--no-pictures", track_no_pictures,
                  "Skip the galleries and animations (pictures/)");

  std::string regress_data, regress_reference;
  int regress_frames = 150;
  bool regress_update = false;
  CLI::App* regress =
      app.add_subcommand("regress", "Short accuracy regression run against reference figures");
  regress->add_option("--data", regress_data, "Dataset root")
      ->required()
      ->check(CLI::ExistingDirectory);
  regress
      ->add_option("--reference", regress_reference,
                   "Reference JSON (results/synthdexter/regression.json)")
      ->required();
  regress->add_option("--frames", regress_frames, "First N frames of each sequence")
      ->capture_default_str();
  regress->add_flag("--update", regress_update,
                    "Write the reference from this run instead of checking");

  BatchArgs ablate_args, sweep_args;
  CLI::App* ablate =
      app.add_subcommand("ablate", "Term ablation: progressive and leave-one-out configurations");
  AddBatchOptions(ablate, ablate_args);
  std::vector<std::string> sweep_params;
  std::string sweep_shard;
  CLI::App* sweep =
      app.add_subcommand("sweep", "Cartesian grid of config values, one evaluation per point");
  AddBatchOptions(sweep, sweep_args);
  sweep->add_option("--param", sweep_params, "KEY=v1,v2,... (repeatable), e.g. weights.col=0.5,1,2")
      ->required();
  sweep->add_option("--shard", sweep_shard, "Run only slice K of N of the grid: K/N");
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  CLI::App* merge =
      app.add_subcommand("merge", "Combine the outputs of sweep shards into one table");
  merge->add_option("dirs", merge_dirs, "Sweep output folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", merge_out,
                    "Where to write sweep.md / sweep.csv (default: the first folder)");

  std::string real_data, real_out, real_config;
  CLI::App* real = app.add_subcommand(
      "real-frames", "Track single real frames of other sensors and report IoU and fingertips");
  real->add_option("--data", real_data, "Real frames root (e.g. tests/data/real_frames)")
      ->required()
      ->check(CLI::ExistingDirectory);
  real->add_option("--out", real_out, "Output folder")->required();
  real->add_option("--config", real_config,
                   "Base tracker config (JSON); each sensor's tracker.json is applied over it")
      ->check(CLI::ExistingFile);

  try {
    app.parse(argc, argv);
    if (*real) return RunRealFrames(real_data, real_out, real_config);
    if (*ablate) return RunAblate(ablate_args);
    if (*sweep) return RunSweep(sweep_args, sweep_params, sweep_shard);
    if (*merge) return RunMerge(merge_dirs, merge_out);
    if (*regress)
      return RunRegress(regress_data, regress_reference, regress_frames, regress_update);
    if (*synth && synth_dev) return RunSynthDev(synth_out, seed, synth_frames);
    if (*synth)
      return RunSynth(synth_out, seed, synth_subject, annotations, synth_sequences, synth_frames);
    if (*eval)
      return RunEval(data, out, sequences, label_axes, max_frames, eval_threads, config_files,
                     write_predictions, !eval_no_pictures);
    if (*score) return RunScore(score_args);
    if (*track)
      return RunTrack(track_data, track_out, track_sequences, track_config, track_frames,
                      track_threads, !track_no_pictures);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}
