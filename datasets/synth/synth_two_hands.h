// The two-hand benchmarks: a left and a right hand in one scene, so that they occlude each
// other for real, each a benchmark subject of its own. Two sets, the same four kinds of
// scene (side by side throughout; approaching until the hands touch and parting; crossing
// in depth, the right hand passing in front of the left; the right hand holding a ball, a
// 68 mm sphere against its palm, part of the scene and not labelled, while the left comes
// close), each with its own palm paths, walls and noise streams:
//  - "synthtwohands" (the test set, synth_two_hands.cc): subjects 7 and 8 (neither
//    synthdexter's 0 nor synthdev's 1-6) performing real Dexter 1 sequences (dexter_fit.h;
//    the left hand the mirrored fit of a right one, scene_mirror.h);
//  - "synthtwohands_dev" (the development set, synth_two_hands_dev.cc): synthdev's
//    subjects 2 (left) and 5 (right) in synthdev's procedural motion
//    (procedural_motion.h; the left hand's mirrored).
// Each hand keeps its source's rotation and finger motion; its global translation is a
// scripted path of the palm centre plus a damped part of its own (two_hand_scenes.h), so
// that the hands stay in view and come together, cross in depth and occlude each other.
// Written by synth_writer.h in the two-hand layout (dexter_reader.h): annotations/left/,
// annotations/right/ and annotations/hands_overlap.txt (hands_overlap.h); with `alone`,
// each sequence S as the single-hand sequences S_right and S_left, the other hand removed
// (two_hand_scenes.h). The labels are every point of each hand, occluded or not: each lies
// on its own hand's surface (ground_truth_points.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "datasets/synth/label_ik.h"
#include "datasets/synth/tof_noise.h"
#include "datasets/synth/two_hand_scenes.h"

namespace handtrack::datasets {

inline constexpr int kTwoHandsLeftSubject = 7;
inline constexpr int kTwoHandsRightSubject = 8;
// The development set's: two of synthdev's subjects.
inline constexpr int kTwoHandsDevLeftSubject = 2;
inline constexpr int kTwoHandsDevRightSubject = 5;

struct SynthTwoHandsOptions {
  std::filesystem::path annotations_dir;  // the Dexter 1 label files, <name>.txt (test set)
  std::filesystem::path out_dir;
  bool dev = false;     // the development set (synthtwohands_dev) instead of the test set
  bool alone = false;   // each hand alone (<seq>_right, <seq>_left) instead of two hands
  uint64_t seed = 1;    // noise (and the development set's motion and walls)
  int max_frames = -1;  // -1 = each sequence's full length
  int threads = 0;      // rendering threads; 0 = hardware concurrency
  LabelIkOptions ik;
  TofNoiseOptions noise;
  Eigen::Vector3d wall_normal{0.08, -0.05, 1.0};  // the test set's (the development set
  double wall_offset_mm = 850;                    // draws one per sequence)
};

// The set's scenes, its motion computed (the test set's inverse kinematics: each scene's
// two fits in parallel unless threads = 1): synthtwohands, or with dev synthtwohands_dev.
TwoHandSet SynthTwoHandsSet(const SynthTwoHandsOptions& options);
TwoHandSet SynthTwoHandsTestSet(const SynthTwoHandsOptions& options);  // synth_two_hands.cc
TwoHandSet SynthTwoHandsDevSet(const SynthTwoHandsOptions& options);   // synth_two_hands_dev.cc

// Writes SynthTwoHandsSet(options) under options.out_dir (WriteTwoHandSet: camera.json,
// synth_info.json, contact_sheet.png, <seq>/...); `progress` receives one line per
// finished sequence.
std::vector<TwoHandsSequenceReport> GenerateSynthTwoHands(
    const SynthTwoHandsOptions& options,
    const std::function<void(const std::string&)>& progress = {});

}  // namespace handtrack::datasets
