// The development set ("synthdev"): where the tracker is tuned. Its own subjects (1..6, none
// of them synthdexter's subject 0) and its own motion (procedural_motion.h, not Dexter 1's),
// rendered and written like synthdexter (synth_writer.h), in the Dexter 1 layout.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "datasets/synth/synth_writer.h"
#include "datasets/synth/tof_noise.h"
#include "tracker/hand_side.h"

namespace handtrack::datasets {

struct SynthDevOptions {
  std::filesystem::path out_dir;
  uint64_t seed = 1;  // motion, walls and noise
  int frames_per_sequence = 520;
  int max_frames = -1;  // -1 = frames_per_sequence
  int threads = 0;      // rendering threads; 0 = hardware concurrency
  // kLeft: every sequence as a left hand, the right hand's scene (and wall) mirrored in the
  // camera frame's x, its labels in <seq>/annotations/left/ (dexter_reader.h).
  HandSide side = HandSide::kRight;
  // The global motion's pace (procedural_motion.h's global_pace): 1 for synthdev, 1.5 for
  // synthdev_fast, whose palm moves about as fast as in Dexter 1's labels.
  double pace = 1;
  TofNoiseOptions noise;
};

// Sequence i's hand (0-based, i < MotionThemes().size()): subject i + 1 as a hand of
// `side`, moving through theme i's procedural motion for `frames` frames at `pace`, drawn
// with the set's seed. What GenerateSynthDev renders, for a test that needs a sequence's
// poses without its files.
SyntheticHand SynthDevHand(size_t sequence, uint64_t seed, int frames, HandSide side,
                           double pace = 1);

// Writes one sequence per motion theme, sequence i (0-based) with subject i + 1, under
// options.out_dir (camera.json, synth_info.json with the subjects' measurements and each
// sequence's fingertip speed, contact_sheet.png, <seq>/...). Returns the frames written.
int GenerateSynthDev(const SynthDevOptions& options,
                     const std::function<void(const std::string&)>& progress = {});

}  // namespace handtrack::datasets
