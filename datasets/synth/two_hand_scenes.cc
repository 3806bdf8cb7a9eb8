#include "datasets/synth/two_hand_scenes.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "datasets/camera_file.h"
#include "datasets/synth/ground_truth_points.h"
#include "datasets/synth/scene_mirror.h"

namespace handtrack::datasets {
namespace {

// Share of a motion's own translation (about its mean) kept on top of the scripted path:
// the hand still moves as its source did, but not out of view or into the other hand.
constexpr double kOwnTranslationGain = 0.3;

constexpr double kBallRadiusMm = 34;   // a 68 mm ball
constexpr double kBallIntoPalmMm = 4;  // pressed into the palm's soft surface
constexpr double kBallDistalMm = 15;   // from the palm centre towards the fingers

// The motion's rotation and joints; its palm centre on the path (mirrored for a left hand,
// whose poses are its mirror image's: synth_writer.h) plus a damped part of its own.
std::vector<SubjectPose> ScriptedPoses(const SubjectHand& subject,
                                       const std::vector<SubjectPose>& source,
                                       const std::vector<PathKey>& path, HandSide side) {
  const size_t n = source.size();
  auto palm_of = [&](const SubjectPose& p) {
    return Eigen::Vector3d(p.wrist_in_camera_mm +
                           p.camera_from_wrist * subject.palm_landmark_in_wrist_mm);
  };
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const SubjectPose& p : source) mean += palm_of(p) / static_cast<double>(n);
  std::vector<SubjectPose> out = source;
  for (size_t f = 0; f < n; ++f) {
    const double t = n > 1 ? double(f) / (n - 1) : 0.0;
    Eigen::Vector3d target = PathAt(path, t);
    if (side == HandSide::kLeft) target = MirrorX(target);
    const Eigen::Vector3d palm = target + kOwnTranslationGain * (palm_of(source[f]) - mean);
    out[f].wrist_in_camera_mm = palm - out[f].camera_from_wrist * subject.palm_landmark_in_wrist_mm;
  }
  return out;
}

// The ball against the palm of a right hand (not mirrored), camera frame.
TaperedCapsule BallInHand(const SubjectHand& subject, const SubjectPose& pose) {
  const double palm_half_thickness_mm = LandmarkDepthsMm(subject)[kDigits];
  const Eigen::Vector3d centre_in_wrist =
      subject.palm_landmark_in_wrist_mm +
      Eigen::Vector3d(kBallDistalMm, 0,
                      -(palm_half_thickness_mm + kBallRadiusMm - kBallIntoPalmMm));
  const Eigen::Vector3d centre = pose.wrist_in_camera_mm + pose.camera_from_wrist * centre_in_wrist;
  return {centre, centre, kBallRadiusMm, kBallRadiusMm};
}

nlohmann::json HandJson(const HandMotion& motion, int subject,
                        const std::vector<LandmarkPoints>& truth) {
  nlohmann::json j = motion.info;
  j["subject"] = subject;
  j["fingertip_speed"] = FingertipSpeed(truth);
  return j;
}

nlohmann::json BallJson() {
  return {{"diameter_mm", 2 * kBallRadiusMm}, {"held_by", "right"}, {"labelled", false}};
}

// The labels' depth range and the frames with a label point outside the image, of every
// hand written.
void LabelExtent(const WrittenSequence& written, int frames, TwoHandsSequenceReport& report) {
  const CameraIntrinsics camera = Senz3dIntrinsics();
  report.min_label_depth_mm = 1e9;
  for (int f = 0; f < frames; ++f) {
    bool outside = false;
    for (const auto& hand : written.truth) {
      for (const Eigen::Vector3d& p : hand[f]) {
        report.min_label_depth_mm = std::min(report.min_label_depth_mm, p.z());
        report.max_label_depth_mm = std::max(report.max_label_depth_mm, p.z());
        const auto uv = camera.Project(p);
        outside |= !uv || uv->x() < 0 || uv->y() < 0 || uv->x() >= camera.width ||
                   uv->y() >= camera.height;
      }
    }
    report.frames_with_label_outside_image += outside;
  }
}

}  // namespace

Eigen::Vector3d PathAt(const std::vector<PathKey>& path, double t) {
  if (t <= path.front().t) return path.front().palm_mm;
  for (size_t k = 1; k < path.size(); ++k) {
    if (t > path[k].t) continue;
    const double s = (t - path[k - 1].t) / (path[k].t - path[k - 1].t);
    const double jerk = s * s * s * (10 - 15 * s + 6 * s * s);
    return path[k - 1].palm_mm + jerk * (path[k].palm_mm - path[k - 1].palm_mm);
  }
  return path.back().palm_mm;
}

SyntheticSequence TwoHandSequence(const TwoHandSet& set, size_t s) {
  const TwoHandScene& scene = set.scenes.at(s);
  if (scene.left.poses.size() != scene.right.poses.size()) {
    throw std::invalid_argument(fmt::format("two-hand scene {}: {} left and {} right poses",
                                            scene.name, scene.left.poses.size(),
                                            scene.right.poses.size()));
  }
  const SubjectHand left = MakeSubject(SubjectMeasurementsOf(set.left_subject));
  const SubjectHand right = MakeSubject(SubjectMeasurementsOf(set.right_subject));
  SyntheticSequence sequence;
  sequence.name = scene.name;
  sequence.hands.push_back(
      {HandSide::kLeft, left,
       ScriptedPoses(left, scene.left.poses, scene.left_path, HandSide::kLeft)});
  sequence.hands.push_back(
      {HandSide::kRight, right,
       ScriptedPoses(right, scene.right.poses, scene.right_path, HandSide::kRight)});
  if (scene.ball_in_right_hand) {
    for (const SubjectPose& pose : sequence.hands[1].poses)
      sequence.objects.push_back({BallInHand(right, pose)});
  }
  sequence.wall_normal = scene.wall_normal;
  sequence.wall_offset_mm = scene.wall_offset_mm;
  return sequence;
}

std::vector<SyntheticSequence> AloneSequences(const SyntheticSequence& two_hands) {
  std::vector<SyntheticSequence> out;
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    SyntheticSequence alone;
    alone.name = fmt::format("{}_{}", two_hands.name, HandSideName(side));
    for (const SyntheticHand& hand : two_hands.hands) {
      if (hand.side == side) alone.hands.push_back(hand);
    }
    // The objects are the right hand's (the ball it holds).
    if (side == HandSide::kRight) alone.objects = two_hands.objects;
    alone.wall_normal = two_hands.wall_normal;
    alone.wall_offset_mm = two_hands.wall_offset_mm;
    out.push_back(std::move(alone));
  }
  return out;
}

std::vector<TwoHandsSequenceReport> WriteTwoHandSet(
    const TwoHandSet& set, const TwoHandWriteOptions& options,
    const std::function<void(const std::string&)>& progress) {
  std::filesystem::create_directories(options.out_dir);
  WriteCameraJson(options.out_dir / "camera.json", Senz3dIntrinsics());
  const std::string dataset = options.alone ? set.dataset + "_alone" : set.dataset;
  const SubjectHand left_subject = MakeSubject(SubjectMeasurementsOf(set.left_subject));
  const SubjectHand right_subject = MakeSubject(SubjectMeasurementsOf(set.right_subject));

  std::vector<TwoHandsSequenceReport> reports;
  std::vector<ContactTile> tiles;
  nlohmann::json info_sequences = nlohmann::json::object();
  for (size_t s = 0; s < set.scenes.size(); ++s) {
    const TwoHandScene& scene = set.scenes[s];
    const SyntheticSequence two_hands = TwoHandSequence(set, s);
    const int frames = static_cast<int>(two_hands.hands[0].poses.size());
    // Every sequence of scene s, two hands or each alone, draws the same noise stream.
    const int sequence_index = set.sequence_index_base + static_cast<int>(s);
    const std::vector<SyntheticSequence> written_sequences =
        options.alone ? AloneSequences(two_hands) : std::vector<SyntheticSequence>{two_hands};
    for (const SyntheticSequence& sequence : written_sequences) {
      WrittenSequence written = WriteSyntheticSequence(
          options.out_dir, sequence, options.noise, options.seed, sequence_index, options.threads);
      for (ContactTile& t : written.tiles) tiles.push_back(std::move(t));

      TwoHandsSequenceReport report;
      report.name = sequence.name;
      report.frames = frames;
      for (int px : written.hands_overlap_px) {
        report.frames_overlapping += px > 0;
        report.max_overlap_px = std::max(report.max_overlap_px, px);
      }
      LabelExtent(written, frames, report);
      reports.push_back(report);

      nlohmann::json seq_info = {
          {"frames", frames},
          {"scenario", scene.description},
          {"label_depth_mm", {report.min_label_depth_mm, report.max_label_depth_mm}},
          {"frames_with_a_label_outside_the_image", report.frames_with_label_outside_image}};
      if (options.alone) {
        const bool right = sequence.hands[0].side == HandSide::kRight;
        seq_info["two_hand_sequence"] = scene.name;
        seq_info["side"] = std::string(HandSideName(sequence.hands[0].side));
        seq_info["hand"] = right ? HandJson(scene.right, set.right_subject, written.truth[0])
                                 : HandJson(scene.left, set.left_subject, written.truth[0]);
        if (right && scene.ball_in_right_hand) seq_info["ball"] = BallJson();
      } else {
        seq_info["hands"] = {{"left", HandJson(scene.left, set.left_subject, written.truth[0])},
                             {"right", HandJson(scene.right, set.right_subject, written.truth[1])}};
        seq_info["frames_with_hands_overlapping"] = report.frames_overlapping;
        seq_info["max_hands_overlap_px"] = report.max_overlap_px;
        if (scene.ball_in_right_hand) seq_info["ball"] = BallJson();
      }
      info_sequences[sequence.name] = seq_info;
      if (progress) {
        progress(fmt::format(
            "{}: {:<16} {:4d} frames, {}labels at {:.0f}-{:.0f} mm, {} frames with a label "
            "outside the image",
            dataset, sequence.name, frames,
            options.alone ? std::string()
                          : fmt::format("hands overlapping in {} (max {} px), ",
                                        report.frames_overlapping, report.max_overlap_px),
            report.min_label_depth_mm, report.max_label_depth_mm,
            report.frames_with_label_outside_image));
      }
    }
  }
  WriteContactSheet(options.out_dir / "contact_sheet.png", tiles);
  nlohmann::json info = set.extra_info;
  info["dataset"] = dataset;
  info["role"] = set.role;
  info["motion"] = set.motion;
  info["seed"] = options.seed;
  info["subjects"] = {{std::to_string(set.left_subject), left_subject.measurements.ToJson()},
                      {std::to_string(set.right_subject), right_subject.measurements.ToJson()}};
  info["sides"] = {{"left", set.left_subject}, {"right", set.right_subject}};
  info["noise"] = NoiseJson(options.noise);
  info["sequences"] = info_sequences;
  if (options.alone) {
    info["alone"] = fmt::format(
        "each sequence S of {} as S_right (the right hand, with the ball it holds) and S_left, "
        "the other hand removed from the same scene: the same subject, poses, frames, wall and "
        "noise stream, the labels that hand's",
        set.dataset);
  } else {
    info["hands_overlap"] =
        "annotations/hands_overlap.txt: per frame the pixels that have both hands' noise-free "
        "silhouettes (digits and palm, no forearm) within 2 px (datasets/synth/hands_overlap.h)";
  }
  std::ofstream(options.out_dir / "synth_info.json") << info.dump(2) << "\n";
  return reports;
}

}  // namespace handtrack::datasets
