// The scene assembly shared by the two-hand sets (synth_two_hands.h): synthtwohands (the
// test set, Dexter 1 motion) and synthtwohands_dev (the development set, procedural
// motion) differ only in their scenarios (palm paths, walls) and where each hand's
// rotation and finger motion come from; everything else is here. Each hand's translation
// is replaced by a scripted path of its palm centre plus a damped part of its motion's own
// translation about its mean; the right hand may hold a ball (part of the scene, not
// labelled). A set is written as two hands in one scene (synth_writer.h's two-hand
// layout), or with `alone` each two-hand sequence S as two single-hand sequences
// S_right (the right hand and the ball) and S_left, each the other hand removed from the
// same scene: the same subject, poses, frames, wall and noise stream (the same sequence
// index), so that away from the removed hand (its silhouette and the pixels next to it,
// where the noise's flying pixels look at the neighbours) an alone frame is the two-hand
// frame exactly, and the labels are that hand's, byte for byte.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "datasets/synth/subject_hand.h"
#include "datasets/synth/synth_writer.h"
#include "datasets/synth/tof_noise.h"

namespace handtrack::datasets {

// The palm centre's position at time t (0 = first frame, 1 = last), camera frame as
// rendered; minimum-jerk moves between the keys, held before the first and after the last.
struct PathKey {
  double t;
  Eigen::Vector3d palm_mm;
};

Eigen::Vector3d PathAt(const std::vector<PathKey>& path, double t);

// One hand's motion from the set's source, as the poses of a right hand (a left hand's are
// its mirror image's, synth_writer.h), with what drove it (for synth_info.json).
struct HandMotion {
  std::vector<SubjectPose> poses;
  nlohmann::json info;  // e.g. the Dexter 1 sequence and the IK residuals, or the theme
};

// One two-hand sequence before its paths are applied.
struct TwoHandScene {
  std::string name;
  std::string description;
  std::vector<PathKey> left_path, right_path;  // as rendered: the left hand's not mirrored
  HandMotion left, right;                      // the same number of poses
  bool ball_in_right_hand = false;
  Eigen::Vector3d wall_normal{0, 0, 1};
  double wall_offset_mm = 850;
};

struct TwoHandSet {
  std::string dataset;  // "synthtwohands", "synthtwohands_dev"
  std::string role;     // "test" or "development"
  std::string motion;   // synth_info.json's description of the motion
  int left_subject = 0, right_subject = 0;
  int sequence_index_base = 0;  // sequence s draws noise stream base + s
  std::vector<TwoHandScene> scenes;
  nlohmann::json extra_info = nlohmann::json::object();  // more keys of synth_info.json
};

// The sequence as rendered: hands left then right, each on its path, the ball (if any) in
// objects. Throws std::invalid_argument when the two motions' frame counts differ.
SyntheticSequence TwoHandSequence(const TwoHandSet& set, size_t scene);

// S_right (the right hand and the objects) and S_left, the other hand removed.
std::vector<SyntheticSequence> AloneSequences(const SyntheticSequence& two_hands);

struct TwoHandWriteOptions {
  std::filesystem::path out_dir;
  uint64_t seed = 1;  // noise
  int threads = 0;    // rendering threads; 0 = hardware concurrency
  TofNoiseOptions noise;
  bool alone = false;  // each hand alone (see above) instead of two hands
};

struct TwoHandsSequenceReport {
  std::string name;
  int frames = 0;
  int frames_overlapping = 0;  // hands_overlap_px > 0 (two hands only)
  int max_overlap_px = 0;
  double min_label_depth_mm = 0, max_label_depth_mm = 0;  // z of every label point
  int frames_with_label_outside_image = 0;
};

// Writes the set under options.out_dir (camera.json, synth_info.json, contact_sheet.png,
// <seq>/...); `progress` receives one line per sequence written.
std::vector<TwoHandsSequenceReport> WriteTwoHandSet(
    const TwoHandSet& set, const TwoHandWriteOptions& options,
    const std::function<void(const std::string&)>& progress = {});

}  // namespace handtrack::datasets
