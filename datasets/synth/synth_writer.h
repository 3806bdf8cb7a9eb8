// Writes one synthetic sequence in the Dexter 1 layout (dexter_reader.h): the hands in each
// pose ray cast in one scene (surface_renderer.h), made noisy (tof_noise.h), the depth PNGs
// and the ground truth (ground_truth_points.h) as Pos3D.txt / Pos2D.txt. Shared by the test
// set (synth_dexter.h), the development set (synth_dev.h) and the two-hand set
// (synth_two_hands.h).
//
// Where the labels go (dexter_reader.h): one right hand, annotations/Pos3D.txt and
// Pos2D.txt, exactly Dexter 1's layout; one left hand, annotations/left/; two hands,
// annotations/left/ and annotations/right/, and annotations/hands_overlap.txt
// (hands_overlap.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "datasets/contact_sheet.h"
#include "datasets/synth/subject_hand.h"
#include "datasets/synth/surface_renderer.h"
#include "datasets/synth/tof_noise.h"
#include "tracker/hand_side.h"

namespace handtrack::datasets {

// One hand of a synthetic scene.
struct SyntheticHand {
  HandSide side = HandSide::kRight;
  SubjectHand subject;
  // One pose per frame. The subjects are built as right hands: a left hand is its subject's
  // scene mirrored in the camera frame's x (scene_mirror.h), so its poses are those of its
  // mirror image (a left hand at camera x = -80 mm is posed at x = +80 mm).
  std::vector<SubjectPose> poses;
};

struct SyntheticSequence {
  std::string name;
  // One hand, or two of different sides, in one scene: they occlude each other.
  std::vector<SyntheticHand> hands;
  // Objects that are not labelled (a held ball), per frame, in the camera frame as rendered
  // (never mirrored): empty, or one list per frame.
  std::vector<std::vector<TaperedCapsule>> objects;
  // The wall behind the hands, as rendered (the caller mirrors it for a mirrored scene).
  Eigen::Vector3d wall_normal{0, 0, 1};
  double wall_offset_mm = 850;
};

using LandmarkPoints = std::array<Eigen::Vector3d, kDigits + 1>;  // 5 fingertips, palm

struct WrittenSequence {
  // Per hand (in SyntheticSequence::hands' order), per frame: the ground truth as written,
  // camera frame (a left hand's mirrored).
  std::vector<std::vector<LandmarkPoints>> truth;
  std::vector<int> hands_overlap_px;  // two hands: per frame (hands_overlap.h); else empty
  std::vector<ContactTile> tiles;     // two frames, for the dataset's contact sheet
};

// `seed` and `sequence_index` seed each frame's noise; the bytes do not depend on `threads`
// (rendering threads, 0 = hardware concurrency). Throws std::invalid_argument when the
// sequence has no hand, more than two, two of one side, or poses or objects whose counts
// differ.
WrittenSequence WriteSyntheticSequence(const std::filesystem::path& out_dir,
                                       const SyntheticSequence& sequence,
                                       const TofNoiseOptions& noise, uint64_t seed,
                                       int sequence_index, int threads);

// Speed of the motion as the Dexter 1 figures state it: per frame, the mean displacement of
// the five fingertips since the last frame (mm); its median, 95th percentile and maximum.
nlohmann::json FingertipSpeed(const std::vector<LandmarkPoints>& truth);

double Percentile(std::vector<double> values, double q);  // linear interpolation

nlohmann::json NoiseJson(const TofNoiseOptions& noise);

}  // namespace handtrack::datasets
