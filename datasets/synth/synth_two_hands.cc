#include "datasets/synth/synth_two_hands.h"

#include <algorithm>
#include <thread>

#include "datasets/label_text.h"
#include "datasets/synth/dexter_fit.h"
#include "datasets/synth/synth_writer.h"

namespace handtrack::datasets {
namespace {

constexpr int kSequenceIndexBase = 100;  // noise streams apart from the other sets'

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

HandMotion DexterMotion(const DexterFit& fit, const HandScript& script) {
  return {fit.poses,
          {{"dexter1_sequence", script.dexter_sequence},
           {"ik_residual_median_mm", Percentile(fit.residuals_mm, 0.5)},
           {"ik_residual_p95_mm", Percentile(fit.residuals_mm, 0.95)}}};
}

}  // namespace

TwoHandSet SynthTwoHandsTestSet(const SynthTwoHandsOptions& options) {
  TwoHandSet set;
  set.dataset = "synthtwohands";
  set.role = "test";
  set.motion =
      "the real Dexter 1 labels (datasets/dexter1_annotations), fitted by inverse kinematics; "
      "each hand's translation a scripted path plus 0.3 of its fit's own about its mean; the "
      "left hand the mirrored fit";
  set.left_subject = kTwoHandsLeftSubject;
  set.right_subject = kTwoHandsRightSubject;
  set.sequence_index_base = kSequenceIndexBase;
  set.extra_info["label_axes_of_source"] = LabelAxesName(kDexterLabelAxes);
  const SubjectHand left_subject = MakeSubject(SubjectMeasurementsOf(kTwoHandsLeftSubject));
  const SubjectHand right_subject = MakeSubject(SubjectMeasurementsOf(kTwoHandsRightSubject));
  for (const Scenario& scenario : TwoHandScenarios()) {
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
    TwoHandScene scene;
    scene.name = scenario.name;
    scene.description = scenario.description;
    scene.left_path = scenario.left.path;
    scene.right_path = scenario.right.path;
    scene.left = DexterMotion(left_fit, scenario.left);
    scene.right = DexterMotion(right_fit, scenario.right);
    scene.ball_in_right_hand = scenario.ball_in_right_hand;
    scene.wall_normal = options.wall_normal;
    scene.wall_offset_mm = options.wall_offset_mm;
    set.scenes.push_back(std::move(scene));
  }
  return set;
}

TwoHandSet SynthTwoHandsSet(const SynthTwoHandsOptions& options) {
  return options.dev ? SynthTwoHandsDevSet(options) : SynthTwoHandsTestSet(options);
}

std::vector<TwoHandsSequenceReport> GenerateSynthTwoHands(
    const SynthTwoHandsOptions& options, const std::function<void(const std::string&)>& progress) {
  TwoHandWriteOptions write;
  write.out_dir = options.out_dir;
  write.seed = options.seed;
  write.threads = options.threads;
  write.noise = options.noise;
  write.alone = options.alone;
  return WriteTwoHandSet(SynthTwoHandsSet(options), write, progress);
}

}  // namespace handtrack::datasets
