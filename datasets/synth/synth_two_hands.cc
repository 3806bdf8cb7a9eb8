#include "datasets/synth/synth_two_hands.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "datasets/camera_file.h"
#include "datasets/label_text.h"
#include "datasets/synth/dexter_fit.h"
#include "datasets/synth/ground_truth_points.h"
#include "datasets/synth/scene_mirror.h"
#include "datasets/synth/synth_writer.h"

namespace handtrack::datasets {
namespace {

// Share of a fit's own translation (about its mean) kept on top of the scripted path: the
// hand still moves as the Dexter 1 actor's did, but not out of view or into the other hand.
constexpr double kOwnTranslationGain = 0.3;

constexpr double kBallRadiusMm = 34;     // a 68 mm ball
constexpr double kBallIntoPalmMm = 4;    // pressed into the palm's soft surface
constexpr double kBallDistalMm = 15;     // from the palm centre towards the fingers
constexpr int kSequenceIndexBase = 100;  // noise streams apart from the other sets'

// The palm centre's position at time t (0 = first frame, 1 = last), camera frame as
// rendered; minimum-jerk moves between the keys, held before the first and after the last.
struct PathKey {
  double t;
  Eigen::Vector3d palm_mm;
};

struct HandScript {
  const char* dexter_sequence;
  std::vector<PathKey> path;
};

struct Scenario {
  const char* name;
  const char* description;
  HandScript left, right;
  bool ball_in_right_hand = false;
};

// A right hand appears on the image's left (x < 0) of a person facing the camera, a left
// hand on its right; both palms towards the camera, thumbs inwards.
const std::vector<Scenario>& TwoHandScenarios() {
  using V = Eigen::Vector3d;
  static const std::vector<Scenario> kScenarios = {
      {"sidebyside",
       "side by side throughout, the palms 260-280 mm apart",
       {"fingerwave", {{0, V(140, 10, 430)}, {0.5, V(130, 0, 410)}, {1, V(140, 15, 440)}}},
       {"adbadd", {{0, V(-135, 10, 410)}, {0.5, V(-130, -5, 430)}, {1, V(-135, 10, 400)}}}},
      {"approach",
       "side by side, then approaching until the hands touch and overlap a little, then apart",
       {"flexex1",
        {{0, V(120, 10, 415)}, {0.35, V(50, 5, 415)}, {0.6, V(45, 5, 420)}, {1, V(115, 10, 410)}}},
       {"fingercount",
        {{0, V(-120, 10, 390)},
         {0.35, V(-50, 5, 390)},
         {0.6, V(-45, 0, 385)},
         {1, V(-115, 10, 395)}}}},
      {"crossing",
       "crossing in depth: the right hand (palm at 365-375 mm) passes in front of the left "
       "(480-490 mm), occluding part of it, and back",
       {"pinch",
        {{0, V(125, 10, 480)},
         {0.45, V(-30, 10, 490)},
         {0.6, V(-30, 10, 490)},
         {1, V(115, 10, 480)}}},
       {"random",
        {{0, V(-120, 15, 375)},
         {0.45, V(40, 5, 365)},
         {0.6, V(40, 5, 365)},
         {1, V(-110, 15, 375)}}}},
      {"ball",
       "the right hand holds a 68 mm ball against its palm; the left hand comes close and goes",
       {"adbadd",
        {{0, V(115, 10, 430)}, {0.4, V(55, 5, 430)}, {0.6, V(55, 5, 430)}, {1, V(110, 10, 420)}}},
       {"tigergrasp", {{0, V(-90, 15, 380)}, {0.5, V(-65, 5, 370)}, {1, V(-85, 15, 385)}}},
       true},
  };
  return kScenarios;
}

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

// The fit's rotation and joints; its palm centre on the path (mirrored for a left hand,
// whose poses are its mirror image's: synth_writer.h) plus a damped part of the fit's own.
std::vector<SubjectPose> ScriptedPoses(const SubjectHand& subject, const DexterFit& fit,
                                       const std::vector<PathKey>& path, HandSide side) {
  const size_t n = fit.poses.size();
  auto palm_of = [&](const SubjectPose& p) {
    return Eigen::Vector3d(p.wrist_in_camera_mm +
                           p.camera_from_wrist * subject.palm_landmark_in_wrist_mm);
  };
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const SubjectPose& p : fit.poses) mean += palm_of(p) / static_cast<double>(n);
  std::vector<SubjectPose> out = fit.poses;
  for (size_t f = 0; f < n; ++f) {
    const double t = n > 1 ? double(f) / (n - 1) : 0.0;
    Eigen::Vector3d target = PathAt(path, t);
    if (side == HandSide::kLeft) target = MirrorX(target);
    const Eigen::Vector3d palm = target + kOwnTranslationGain * (palm_of(fit.poses[f]) - mean);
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

nlohmann::json HandJson(const HandScript& script, int subject, const DexterFit& fit,
                        const std::vector<LandmarkPoints>& truth) {
  return {{"subject", subject},
          {"dexter1_sequence", script.dexter_sequence},
          {"ik_residual_median_mm", Percentile(fit.residuals_mm, 0.5)},
          {"ik_residual_p95_mm", Percentile(fit.residuals_mm, 0.95)},
          {"fingertip_speed", FingertipSpeed(truth)}};
}

}  // namespace

std::vector<TwoHandsSequenceReport> GenerateSynthTwoHands(
    const SynthTwoHandsOptions& options, const std::function<void(const std::string&)>& progress) {
  const CameraIntrinsics camera = Senz3dIntrinsics();
  std::filesystem::create_directories(options.out_dir);
  WriteCameraJson(options.out_dir / "camera.json", camera);
  const SubjectHand left_subject = MakeSubject(SubjectMeasurementsOf(kTwoHandsLeftSubject));
  const SubjectHand right_subject = MakeSubject(SubjectMeasurementsOf(kTwoHandsRightSubject));

  std::vector<TwoHandsSequenceReport> reports;
  std::vector<ContactTile> tiles;
  nlohmann::json info_sequences = nlohmann::json::object();
  const auto& scenarios = TwoHandScenarios();
  for (size_t s = 0; s < scenarios.size(); ++s) {
    const Scenario& scenario = scenarios[s];
    auto label_file = [&](const HandScript& h) {
      return options.annotations_dir / (std::string(h.dexter_sequence) + ".txt");
    };
    int frames = static_cast<int>(std::min(ReadPos3D(label_file(scenario.left)).size(),
                                           ReadPos3D(label_file(scenario.right)).size()));
    if (options.max_frames >= 0) frames = std::min(frames, options.max_frames);

    // The two fits are independent: one thread each unless told to use one.
    DexterFit left_fit, right_fit;
    auto fit_left = [&] {
      left_fit = FitDexterSequence(left_subject, label_file(scenario.left), frames, options.ik);
    };
    auto fit_right = [&] {
      right_fit = FitDexterSequence(right_subject, label_file(scenario.right), frames, options.ik);
    };
    if (options.threads == 1) {
      fit_left(), fit_right();
    } else {
      std::thread other(fit_left);
      fit_right();
      other.join();
    }

    SyntheticSequence sequence;
    sequence.name = scenario.name;
    sequence.hands.push_back(
        {HandSide::kLeft, left_subject,
         ScriptedPoses(left_subject, left_fit, scenario.left.path, HandSide::kLeft)});
    sequence.hands.push_back(
        {HandSide::kRight, right_subject,
         ScriptedPoses(right_subject, right_fit, scenario.right.path, HandSide::kRight)});
    if (scenario.ball_in_right_hand) {
      for (const SubjectPose& pose : sequence.hands[1].poses)
        sequence.objects.push_back({BallInHand(right_subject, pose)});
    }
    sequence.wall_normal = options.wall_normal;
    sequence.wall_offset_mm = options.wall_offset_mm;
    WrittenSequence written =
        WriteSyntheticSequence(options.out_dir, sequence, options.noise, options.seed,
                               kSequenceIndexBase + static_cast<int>(s), options.threads);
    for (ContactTile& t : written.tiles) tiles.push_back(std::move(t));

    TwoHandsSequenceReport report;
    report.name = scenario.name;
    report.frames = frames;
    report.min_label_depth_mm = 1e9;
    for (int f = 0; f < frames; ++f) {
      report.frames_overlapping += written.hands_overlap_px[f] > 0;
      report.max_overlap_px = std::max(report.max_overlap_px, written.hands_overlap_px[f]);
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
    reports.push_back(report);
    nlohmann::json seq_info = {
        {"frames", frames},
        {"scenario", scenario.description},
        {"hands",
         {{"left", HandJson(scenario.left, kTwoHandsLeftSubject, left_fit, written.truth[0])},
          {"right", HandJson(scenario.right, kTwoHandsRightSubject, right_fit, written.truth[1])}}},
        {"frames_with_hands_overlapping", report.frames_overlapping},
        {"max_hands_overlap_px", report.max_overlap_px},
        {"label_depth_mm", {report.min_label_depth_mm, report.max_label_depth_mm}},
        {"frames_with_a_label_outside_the_image", report.frames_with_label_outside_image}};
    if (scenario.ball_in_right_hand) {
      seq_info["ball"] = {
          {"diameter_mm", 2 * kBallRadiusMm}, {"held_by", "right"}, {"labelled", false}};
    }
    info_sequences[scenario.name] = seq_info;
    if (progress) {
      progress(fmt::format(
          "synth-two-hands: {:<10} {:4d} frames, hands overlapping in {} (max {} px), labels at "
          "{:.0f}-{:.0f} mm, {} frames with a label outside the image",
          scenario.name, frames, report.frames_overlapping, report.max_overlap_px,
          report.min_label_depth_mm, report.max_label_depth_mm,
          report.frames_with_label_outside_image));
    }
  }
  WriteContactSheet(options.out_dir / "contact_sheet.png", tiles);
  const nlohmann::json info = {
      {"dataset", "synthtwohands"},
      {"role", "test"},
      {"motion",
       "the real Dexter 1 labels (datasets/dexter1_annotations), fitted by inverse kinematics; "
       "each hand's translation a scripted path plus 0.3 of its fit's own about its mean; the "
       "left hand the mirrored fit"},
      {"seed", options.seed},
      {"subjects",
       {{std::to_string(kTwoHandsLeftSubject), left_subject.measurements.ToJson()},
        {std::to_string(kTwoHandsRightSubject), right_subject.measurements.ToJson()}}},
      {"sides", {{"left", kTwoHandsLeftSubject}, {"right", kTwoHandsRightSubject}}},
      {"label_axes_of_source", LabelAxesName(kDexterLabelAxes)},
      {"hands_overlap",
       "annotations/hands_overlap.txt: per frame the pixels that have both hands' noise-free "
       "silhouettes (digits and palm, no forearm) within 2 px (datasets/synth/hands_overlap.h)"},
      {"noise", NoiseJson(options.noise)},
      {"sequences", info_sequences}};
  std::ofstream(options.out_dir / "synth_info.json") << info.dump(2) << "\n";
  return reports;
}

}  // namespace handtrack::datasets
