// Writes one synthetic sequence in the Dexter 1 layout (dexter_reader.h): the subject in
// each pose ray cast (surface_renderer.h), made noisy (tof_noise.h), the depth PNGs and
// the ground truth (ground_truth_points.h) as Pos3D.txt / Pos2D.txt. Shared by the test
// set (synth_dexter.h) and the development set (synth_dev.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "datasets/contact_sheet.h"
#include "datasets/synth/subject_hand.h"
#include "datasets/synth/tof_noise.h"

namespace handtrack::datasets {

struct SyntheticSequence {
  std::string name;
  SubjectHand subject;
  std::vector<SubjectPose> poses;  // one per frame
  Eigen::Vector3d wall_normal{0, 0, 1};
  double wall_offset_mm = 850;
};

struct WrittenSequence {
  std::vector<std::array<Eigen::Vector3d, kDigits + 1>> truth;  // per frame, camera frame
  std::vector<ContactTile> tiles;  // two frames, for the dataset's contact sheet
};

// `seed` and `sequence_index` seed each frame's noise; the bytes do not depend on `threads`
// (rendering threads, 0 = hardware concurrency).
WrittenSequence WriteSyntheticSequence(const std::filesystem::path& out_dir,
                                       const SyntheticSequence& sequence,
                                       const TofNoiseOptions& noise, uint64_t seed,
                                       int sequence_index, int threads);

// Speed of the motion as the Dexter 1 figures state it: per frame, the mean displacement of
// the five fingertips since the last frame (mm); its median, 95th percentile and maximum.
nlohmann::json FingertipSpeed(const std::vector<std::array<Eigen::Vector3d, kDigits + 1>>& truth);

double Percentile(std::vector<double> values, double q);  // linear interpolation

nlohmann::json NoiseJson(const TofNoiseOptions& noise);

}  // namespace handtrack::datasets
