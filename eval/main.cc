// handtrack: the command-line program. Thin: declares the command line, binding each
// subcommand's options to its options struct, and calls that subcommand's one function
// (eval/run_*.h, datasets/synth/run_synth.h).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <array>
#include <exception>
#include <optional>
#include <string>

#include "datasets/label_axes.h"
#include "datasets/synth/run_synth.h"
#include "eval/run_batch.h"
#include "eval/run_eval.h"
#include "eval/run_real_frames.h"
#include "eval/run_regress.h"
#include "eval/run_score.h"
#include "eval/run_time_two_hands.h"
#include "eval/run_track.h"
#include "eval/score.h"

namespace {

namespace ev = handtrack::eval;

// Option values checked after parsing, reported as CLI11 usage errors (exit code >= 100).
std::optional<handtrack::datasets::LabelAxes> LabelAxesOption(const std::string& option,
                                                              const std::string& value) {
  if (value.empty()) return std::nullopt;
  const auto axes = handtrack::datasets::ParseLabelAxes(value);
  if (!axes) throw CLI::ValidationError(option, "must be one of as-is, neg-x, neg-y, neg-xy");
  return axes;
}

std::array<int, 5> TipsOption(const std::string& value) {
  const auto tips = ev::ParseTipJoints(value);
  if (!tips)
    throw CLI::ValidationError("--tips", "expected five joint numbers >= 1, e.g. 8,24,20,16,12");
  return *tips;
}

void AddBatchOptions(CLI::App* app, ev::BatchCommandOptions& o) {
  app->add_option("--data", o.data_dir, "Dataset root")->required()->check(CLI::ExistingDirectory);
  app->add_option("--out", o.out_dir, "Output folder")->required();
  app->add_option("--sequences", o.sequences, "Comma-separated sequence names (default: all)");
  app->add_option("--config", o.config_file, "Base tracker config (JSON)")
      ->check(CLI::ExistingFile);
  app->add_option("--threads", o.threads,
                  "Threads (0 = all cores): sequences at once, each with all configurations")
      ->capture_default_str();
  app->add_option("--max-frames", o.max_frames, "Only the first N frames of each sequence");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"handtrack: hand tracking benchmark and evaluation harness"};
  app.require_subcommand(1);

  handtrack::datasets::SynthCommandOptions synth_o;
  synth_o.annotations_dir = HT_ANNOTATIONS_DIR;
  CLI::App* synth = app.add_subcommand(
      "synth",
      "Write the synthetic test set (synthdexter), with --dev the development set, with "
      "--two-hands the two-hand set (synthtwohands; with --dev synthtwohands_dev; with --alone "
      "each hand alone)");
  synth->add_option("--out", synth_o.out_dir, "Output folder")->required();
  synth->add_option("--seed", synth_o.seed, "Noise seed")->capture_default_str();
  synth
      ->add_option("--subject", synth_o.subject,
                   "Subject K: 0 = the default subject of synthdexter, K >= 1 drawn from a "
                   "seeded distribution of adult hands")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  synth
      ->add_option("--annotations", synth_o.annotations_dir,
                   "Folder of Dexter 1 label files <seq>.txt")
      ->capture_default_str()
      ->check(CLI::ExistingDirectory);
  CLI::Option* dev_flag =
      synth->add_flag("--dev", synth_o.dev,
                      "Write the development set (synthdev: subjects 1-6, procedural motion) "
                      "instead of synthdexter; with --two-hands the two-hand development set "
                      "(synthtwohands_dev: subjects 2 and 5, procedural motion)");
  CLI::Option* two_hands_flag =
      synth->add_flag("--two-hands", synth_o.two_hands,
                      "Write the two-hand set (synthtwohands: subjects 7 and 8, a left and a "
                      "right hand, Dexter 1 motion) instead of synthdexter");
  synth
      ->add_flag("--alone", synth_o.alone,
                 "With --two-hands: each two-hand sequence S as S_right and S_left, the other "
                 "hand removed (the same scene, motion, frames and noise)")
      ->needs(two_hands_flag);
  synth
      ->add_flag("--mirror", synth_o.mirror,
                 "Write the same set as a left hand: every scene mirrored in the camera's x, "
                 "labels in <seq>/annotations/left/ (synthdexter or --dev)")
      ->excludes(two_hands_flag);
  synth
      ->add_option("--pace", synth_o.pace,
                   "With --dev (one hand): the global motion that many times faster, the same "
                   "waypoints reached sooner (synthdev_fast: 1.5, its palm about as fast as in "
                   "Dexter 1's labels)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->needs(dev_flag)
      ->excludes(two_hands_flag);
  synth->add_option("--sequences", synth_o.sequences, "Comma-separated subset (default: all 7)");
  synth->add_option("--max-frames", synth_o.max_frames, "Only the first N frames of each sequence");

  ev::EvalCommandOptions eval_o;
  std::string eval_label_axes;
  CLI::App* eval = app.add_subcommand("eval", "Evaluate on a dataset in the Dexter 1 layout");
  eval->add_option("--data", eval_o.run.data_dir, "Dataset root")
      ->required()
      ->check(CLI::ExistingDirectory);
  eval->add_option("--out", eval_o.run.out_dir, "Output folder")->required();
  eval->add_option("--sequences", eval_o.run.sequences,
                   "Comma-separated sequence names (default: all)");
  eval->add_option("--label-axes", eval_label_axes,
                   "Override the label axes: as-is, neg-x, neg-y, neg-xy");
  eval->add_option("--max-frames", eval_o.run.max_frames,
                   "Only the first N frames of each sequence");
  eval->add_option("--threads", eval_o.run.threads, "Threads (0 = all cores): sequences at once")
      ->check(CLI::NonNegativeNumber);
  eval->add_option("--config", eval_o.config_files,
                   "Tracker config (JSON), default: every default (the project's default "
                   "tracker); repeat to add rows named after the files")
      ->check(CLI::ExistingFile);
  eval->add_flag("--write-predictions", eval_o.write_predictions,
                 "Also write each method's fingertips to OUT/predictions/<method>/<sequence>.txt "
                 "(of two hands right/ and left/<sequence>.txt: the format handtrack score reads)");

  ev::ScoreCommandOptions score_o;
  std::string score_tips = "1,2,3,4,5", score_pred_axes = "as-is", score_label_axes;
  CLI::App* score = app.add_subcommand(
      "score", "Score predictions written by another program against a dataset's labels");
  score
      ->add_option("--data", score_o.data_dir,
                   "Labels: a dataset root (<seq>/annotations/Pos3D.txt, depth optional) or a "
                   "folder of <seq>.txt label files")
      ->required()
      ->check(CLI::ExistingDirectory);
  score
      ->add_option("--pred", score_o.pred_dir,
                   "Predictions: <pred>/<sequence>.txt, a line per frame, x y z per joint (mm); "
                   "a hand with a side, or two hands: <pred>/right/ and <pred>/left/<sequence>.txt")
      ->required()
      ->check(CLI::ExistingDirectory);
  score->add_option("--out", score_o.out_dir, "Output folder")->required();
  score->add_option("--name", score_o.name, "Method name (default: the --pred folder's name)");
  score
      ->add_option("--tips", score_tips,
                   "1-based joints of the thumb, index, middle, ring and little fingertip")
      ->capture_default_str();
  score
      ->add_option("--pred-axes", score_pred_axes,
                   "Axes of the predictions relative to the labels: as-is, neg-x, neg-y, neg-xy")
      ->capture_default_str();
  score->add_option("--label-axes", score_label_axes,
                    "Axes of the labels when there is no depth to check them (default as-is)");
  score->add_option("--sequences", score_o.sequences,
                    "Comma-separated sequence names (default: all)");

  bool eval_no_pictures = false;
  eval->add_flag("--no-pictures", eval_no_pictures,
                 "Skip the galleries and animations (pictures/)");

  ev::TrackCommandOptions track_o;
  bool track_no_pictures = false;
  CLI::App* track = app.add_subcommand(
      "track",
      "Run the tracker on a recording without labels (the Dexter 1 layout, or a folder of depth "
      "PNGs and a camera.json): fingertips, poses, diagnostics, pictures");
  track->add_option("--data", track_o.run.data_dir, "Recording root")
      ->required()
      ->check(CLI::ExistingDirectory);
  track->add_option("--out", track_o.run.out_dir, "Output folder")->required();
  track->add_option("--sequences", track_o.run.sequences,
                    "Comma-separated sequence names (default: all)");
  track
      ->add_option("--config", track_o.config_file,
                   "Tracker config (JSON), default: every default (the project's default "
                   "tracker)")
      ->check(CLI::ExistingFile);
  track->add_option("--max-frames", track_o.run.max_frames,
                    "Only the first N frames of each sequence");
  track->add_option("--threads", track_o.run.threads, "Threads (0 = all cores): sequences at once")
      ->check(CLI::NonNegativeNumber);
  track->add_flag("--no-pictures", track_no_pictures,
                  "Skip the galleries and animations (pictures/)");

  ev::RegressCommandOptions regress_o;
  CLI::App* regress =
      app.add_subcommand("regress", "Short accuracy regression run against reference figures");
  regress->add_option("--data", regress_o.data_dir, "Dataset root")
      ->required()
      ->check(CLI::ExistingDirectory);
  regress
      ->add_option("--reference", regress_o.reference_file,
                   "Reference JSON (results/synthdexter/regression.json)")
      ->required();
  regress->add_option("--frames", regress_o.frames, "First N frames of each sequence")
      ->capture_default_str();
  regress->add_flag("--update", regress_o.update,
                    "Write the reference from this run instead of checking");

  ev::BatchCommandOptions ablate_o;
  ev::SweepCommandOptions sweep_o;
  CLI::App* ablate =
      app.add_subcommand("ablate", "Term ablation: progressive and leave-one-out configurations");
  AddBatchOptions(ablate, ablate_o);
  CLI::App* sweep =
      app.add_subcommand("sweep", "Cartesian grid of config values, one evaluation per point");
  AddBatchOptions(sweep, sweep_o.batch);
  sweep
      ->add_option("--param", sweep_o.params,
                   "KEY=v1,v2,... (repeatable), e.g. weights.col=0.5,1,2")
      ->required();
  sweep->add_option("--shard", sweep_o.shard, "Run only slice K of N of the grid: K/N");
  ev::MergeCommandOptions merge_o;
  CLI::App* merge =
      app.add_subcommand("merge", "Combine the outputs of sweep shards into one table");
  merge->add_option("dirs", merge_o.dirs, "Sweep output folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_option("--out", merge_o.out_dir,
                    "Where to write sweep.md / sweep.csv (default: the first folder)");

  ev::RealFramesCommandOptions real_o;
  CLI::App* real = app.add_subcommand(
      "real-frames", "Track single real frames of other sensors and report IoU and fingertips");
  real->add_option("--data", real_o.data_dir, "Real frames root (e.g. tests/data/real_frames)")
      ->required()
      ->check(CLI::ExistingDirectory);
  real->add_option("--out", real_o.out_dir, "Output folder")->required();
  real->add_option("--config", real_o.config_file,
                   "Base tracker config (JSON); each sensor's tracker.json is applied over it")
      ->check(CLI::ExistingFile);

  ev::TimeTwoHandsOptions time2_o;
  CLI::App* time2 = app.add_subcommand(
      "time-two-hands",
      "Frame time of the two-hand tracker against each hand alone, timed in one process");
  time2->add_option("--data", time2_o.two_hands_dir, "Two-hand set (e.g. data/synthtwohands)")
      ->required()
      ->check(CLI::ExistingDirectory);
  time2->add_option("--alone", time2_o.alone_dir, "Its hands alone (<seq>_right, <seq>_left)")
      ->required()
      ->check(CLI::ExistingDirectory);
  time2->add_option("--config", time2_o.two_hands_config_file, "Two-hand tracker config (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  time2->add_option("--right-config", time2_o.right_config_file, "Right hand alone (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  time2->add_option("--left-config", time2_o.left_config_file, "Left hand alone (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  time2->add_option("--sequences", time2_o.sequences,
                    "Comma-separated two-hand sequences (default: all)");
  time2->add_option("--max-frames", time2_o.max_frames, "Only the first N frames of each");
  time2->add_option("--out", time2_o.out_file, "JSON of the medians and the ratio");

  // The source tree: git revisions and the published results.
  eval_o.run.source_dir = track_o.run.source_dir = score_o.source_dir = regress_o.source_dir =
      ablate_o.source_dir = sweep_o.batch.source_dir = real_o.source_dir = time2_o.source_dir =
          HT_SOURCE_DIR;

  try {
    app.parse(argc, argv);
    if (*real) return ev::RunRealFramesCommand(real_o);
    if (*ablate) return ev::RunAblateCommand(ablate_o);
    if (*sweep) return ev::RunSweepCommand(sweep_o);
    if (*merge) return ev::RunMergeCommand(merge_o);
    if (*regress) return ev::RunRegressCommand(regress_o);
    if (*time2) return ev::RunTimeTwoHandsCommand(time2_o);
    if (*synth) return handtrack::datasets::RunSynthCommand(synth_o);
    if (*eval) {
      eval_o.label_axes = LabelAxesOption("--label-axes", eval_label_axes);
      eval_o.run.pictures = !eval_no_pictures;
      return ev::RunEvalCommand(eval_o);
    }
    if (*score) {
      score_o.label_axes = LabelAxesOption("--label-axes", score_label_axes);
      score_o.tips_1based = TipsOption(score_tips);
      // --pred-axes has a default; an empty value is as bad as a misspelt one.
      const auto pred_axes = LabelAxesOption("--pred-axes", score_pred_axes);
      if (!pred_axes)
        throw CLI::ValidationError("--pred-axes", "must be one of as-is, neg-x, neg-y, neg-xy");
      score_o.pred_axes = *pred_axes;
      return ev::RunScoreCommand(score_o);
    }
    if (*track) {
      track_o.run.pictures = !track_no_pictures;
      return ev::RunTrackCommand(track_o);
    }
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
  return 0;
}
