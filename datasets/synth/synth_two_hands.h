// The two-hand benchmark ("synthtwohands"): a left and a right hand in one scene, each a
// benchmark subject of its own (subjects 7 and 8: neither synthdexter's 0 nor synthdev's
// 1-6) performing a real Dexter 1 sequence (dexter_fit.h; the left hand is the mirrored fit
// of a right one, scene_mirror.h). Each hand keeps its fit's rotation and finger motion; its
// global translation is replaced by a scripted path of the palm centre plus a damped part
// of the fit's own translation about its mean, so that the hands stay in view (palms at
// 320-480 mm from the camera) and come together, cross in depth and occlude each other.
// Written by synth_writer.h in the two-hand layout (dexter_reader.h): annotations/left/,
// annotations/right/ and annotations/hands_overlap.txt (hands_overlap.h). The labels are
// every point of each hand, occluded or not: each lies on its own hand's surface
// (ground_truth_points.h).
//
// The sequences (synth_two_hands.cc): side by side throughout; approaching until the
// hands touch and parting; crossing in depth, the right hand passing in front of the left;
// the right hand holding a ball (a 68 mm sphere against its palm, part of the scene and not
// labelled) while the left comes close.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "datasets/synth/label_ik.h"
#include "datasets/synth/tof_noise.h"

namespace handtrack::datasets {

inline constexpr int kTwoHandsLeftSubject = 7;
inline constexpr int kTwoHandsRightSubject = 8;

struct SynthTwoHandsOptions {
  std::filesystem::path annotations_dir;  // the Dexter 1 label files, <name>.txt
  std::filesystem::path out_dir;
  uint64_t seed = 1;    // noise
  int max_frames = -1;  // -1 = each sequence's full length
  int threads = 0;      // rendering threads; 0 = hardware concurrency
  LabelIkOptions ik;
  TofNoiseOptions noise;
  Eigen::Vector3d wall_normal{0.08, -0.05, 1.0};
  double wall_offset_mm = 850;
};

struct TwoHandsSequenceReport {
  std::string name;
  int frames = 0;
  int frames_overlapping = 0;  // hands_overlap_px > 0
  int max_overlap_px = 0;
  double min_label_depth_mm = 0, max_label_depth_mm = 0;  // z of every label point
  int frames_with_label_outside_image = 0;
};

// Writes the set under options.out_dir (camera.json, synth_info.json, contact_sheet.png,
// <seq>/...); `progress` receives one line per finished sequence.
std::vector<TwoHandsSequenceReport> GenerateSynthTwoHands(
    const SynthTwoHandsOptions& options,
    const std::function<void(const std::string&)>& progress = {});

}  // namespace handtrack::datasets
