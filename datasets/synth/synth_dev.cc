#include "datasets/synth/synth_dev.h"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "datasets/camera_file.h"
#include "datasets/synth/procedural_motion.h"
#include "datasets/synth/scene_mirror.h"
#include "datasets/synth/synth_writer.h"

namespace handtrack::datasets {

namespace {

// Sequence i's motion and noise seed.
uint64_t SequenceSeed(uint64_t seed, size_t sequence) { return seed * 7919 + sequence; }

}  // namespace

SyntheticHand SynthDevHand(size_t sequence, uint64_t seed, int frames, HandSide side, double pace) {
  MotionOptions motion;
  motion.frames = frames;
  motion.global_pace = pace;
  motion.theme = MotionThemes().at(sequence);
  SyntheticHand hand{side, MakeSubject(SubjectMeasurementsOf(static_cast<int>(sequence) + 1)), {}};
  hand.poses = ProceduralMotion(hand.subject, motion, SequenceSeed(seed, sequence));
  return hand;
}

int GenerateSynthDev(const SynthDevOptions& options,
                     const std::function<void(const std::string&)>& progress) {
  std::filesystem::create_directories(options.out_dir);
  WriteCameraJson(options.out_dir / "camera.json", Senz3dIntrinsics());
  const int frames = options.max_frames >= 0
                         ? std::min(options.max_frames, options.frames_per_sequence)
                         : options.frames_per_sequence;
  std::vector<ContactTile> tiles;
  nlohmann::json subjects = nlohmann::json::object(), sequences = nlohmann::json::object();
  int total = 0;
  const auto& themes = MotionThemes();
  for (size_t i = 0; i < themes.size(); ++i) {
    const int subject_id = static_cast<int>(i) + 1;
    const uint64_t seed = SequenceSeed(options.seed, i);
    SyntheticSequence sequence;
    sequence.name = fmt::format("{}_s{}", themes[i], subject_id);
    SyntheticHand hand = SynthDevHand(i, options.seed, frames, options.side, options.pace);
    const SubjectMeasurements measurements = hand.subject.measurements;
    sequence.hands.push_back(std::move(hand));
    NoiseRng wall(seed ^ 0xA11ull);
    sequence.wall_normal = {0.2 * wall.Uniform() - 0.1, 0.2 * wall.Uniform() - 0.1, 1.0};
    // A left hand: the right hand's scene mirrored, the wall with it.
    if (options.side == HandSide::kLeft) sequence.wall_normal = MirrorX(sequence.wall_normal);
    sequence.wall_offset_mm = 750 + 250 * wall.Uniform();
    const WrittenSequence written =
        WriteSyntheticSequence(options.out_dir, sequence, options.noise, options.seed,
                               static_cast<int>(i), options.threads);
    for (const ContactTile& t : written.tiles) tiles.push_back(t);
    const nlohmann::json speed = FingertipSpeed(written.truth[0]);
    subjects[std::to_string(subject_id)] = measurements.ToJson();
    sequences[sequence.name] = {{"frames", frames},
                                {"subject", subject_id},
                                {"theme", themes[i]},
                                {"wall_offset_mm", sequence.wall_offset_mm},
                                {"fingertip_speed", speed}};
    total += frames;
    if (progress) {
      progress(fmt::format(
          "synth-dev: {:<12} {:4d} frames, subject {} (hand length {:.0f} mm), fingertip speed "
          "median {:.1f} mm/frame, p95 {:.1f}",
          sequence.name, frames, subject_id, measurements.hand_length_mm,
          speed["median_mm_per_frame"].get<double>(), speed["p95_mm_per_frame"].get<double>()));
    }
  }
  WriteContactSheet(options.out_dir / "contact_sheet.png", tiles);
  nlohmann::json info = {
      {"dataset", "synthdev"},
      {"role", "development"},
      {"motion",
       options.pace == 1
           ? std::string("procedural (datasets/synth/procedural_motion.h), not Dexter 1's")
           : fmt::format("procedural (datasets/synth/procedural_motion.h), not Dexter "
                         "1's, its global motion {} times faster than synthdev's",
                         options.pace)},
      {"seed", options.seed},
      {"subjects", subjects},
      {"noise", NoiseJson(options.noise)},
      {"sequences", sequences}};
  // Only a faster set says so (synthdev's file stays as it was before the pace).
  if (options.pace != 1) info["global_pace"] = options.pace;
  // Only a mirrored set says so: the right-hand one's file stays as it was before left hands.
  if (options.side == HandSide::kLeft) {
    info["side"] = std::string(HandSideName(options.side));
    info["mirror"] = "each right-hand scene mirrored in the camera frame's x (scene_mirror.h)";
  }
  std::ofstream(options.out_dir / "synth_info.json") << info.dump(2) << "\n";
  return total;
}

}  // namespace handtrack::datasets
