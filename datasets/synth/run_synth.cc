#include "datasets/synth/run_synth.h"

#include <fmt/format.h>

#include <chrono>

#include "datasets/comma_list.h"
#include "datasets/synth/synth_dev.h"
#include "datasets/synth/synth_dexter.h"
#include "datasets/synth/synth_two_hands.h"

namespace handtrack::datasets {
namespace {

void PrintProgress(const std::string& line) { fmt::print(stderr, "{}\n", line); }

int RunSynthDexter(const SynthCommandOptions& o) {
  SynthOptions options;
  options.out_dir = o.out_dir;
  options.seed = o.seed;
  options.subject = o.subject;
  options.annotations_dir = o.annotations_dir;
  options.sequences = SplitCommaList(o.sequences);
  options.max_frames = o.max_frames;
  if (o.mirror) options.side = HandSide::kLeft;
  const auto report = GenerateSynthDexter(options, PrintProgress);
  int frames = 0;
  for (const auto& s : report.sequences) frames += s.frames;
  fmt::print("synth: wrote {} frames of {} sequences to {} in {:.1f} s\n", frames,
             report.sequences.size(), o.out_dir, report.seconds);
  return 0;
}

int RunSynthDev(const SynthCommandOptions& o) {
  SynthDevOptions options;
  options.out_dir = o.out_dir;
  options.seed = o.seed;
  options.max_frames = o.max_frames;
  options.pace = o.pace;
  if (o.mirror) options.side = HandSide::kLeft;
  const auto start = std::chrono::steady_clock::now();
  const int frames = GenerateSynthDev(options, PrintProgress);
  fmt::print("synth: wrote the development set{}, {} frames, to {} in {:.1f} s\n",
             o.pace != 1 ? fmt::format(" at global pace {}", o.pace) : "", frames, o.out_dir,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}

int RunSynthTwoHands(const SynthCommandOptions& o) {
  SynthTwoHandsOptions options;
  options.annotations_dir = o.annotations_dir;
  options.out_dir = o.out_dir;
  options.seed = o.seed;
  options.max_frames = o.max_frames;
  options.dev = o.dev;
  options.alone = o.alone;
  const auto start = std::chrono::steady_clock::now();
  const auto reports = GenerateSynthTwoHands(options, PrintProgress);
  int frames = 0;
  for (const auto& r : reports) frames += r.frames;
  fmt::print("synth: wrote the two-hand {} set{}, {} frames of {} sequences, to {} in {:.1f} s\n",
             o.dev ? "development" : "test", o.alone ? " with each hand alone" : "", frames,
             reports.size(), o.out_dir,
             std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}

}  // namespace

int RunSynthCommand(const SynthCommandOptions& options) {
  if (options.two_hands) return RunSynthTwoHands(options);
  return options.dev ? RunSynthDev(options) : RunSynthDexter(options);
}

}  // namespace handtrack::datasets
