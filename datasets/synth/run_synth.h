// `handtrack synth`: writes synthdexter or, with dev, synthdev, and prints what it wrote.
#pragma once

#include <cstdint>
#include <string>

namespace handtrack::datasets {

struct SynthCommandOptions {
  std::string out_dir;
  uint64_t seed = 1;
  bool dev = false;  // the development set (synthdev) instead of the test set
  // synthdexter only: the subject (0 = its default), the label files, a subset.
  int subject = 0;
  std::string annotations_dir;
  std::string sequences;  // comma-separated; empty = all seven
  int max_frames = -1;
};

// Progress on stderr, a summary line on stdout; returns the exit code.
int RunSynthCommand(const SynthCommandOptions& options);

}  // namespace handtrack::datasets
