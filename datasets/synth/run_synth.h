// `handtrack synth`: writes synthdexter, with dev synthdev, with two_hands synthtwohands
// (and dev synthtwohands_dev; alone each hand of either alone), and prints what it wrote.
#pragma once

#include <cstdint>
#include <string>

namespace handtrack::datasets {

struct SynthCommandOptions {
  std::string out_dir;
  uint64_t seed = 1;
  bool dev = false;             // the development set (synthdev) instead of the test set
  bool two_hands = false;       // the two-hand set (synthtwohands; with dev synthtwohands_dev)
  bool alone = false;           // two_hands only: each hand alone (<seq>_right, <seq>_left)
  bool mirror = false;          // synthdexter or synthdev as a left hand (scene_mirror.h)
  double pace = 1;              // dev only, not two_hands: synth_dev.h's pace
  std::string annotations_dir;  // the Dexter 1 label files (synthdexter, synthtwohands)
  // synthdexter only: the subject (0 = its default), a subset.
  int subject = 0;
  std::string sequences;  // comma-separated; empty = all seven
  int max_frames = -1;
};

// Progress on stderr, a summary line on stdout; returns the exit code.
int RunSynthCommand(const SynthCommandOptions& options);

}  // namespace handtrack::datasets
