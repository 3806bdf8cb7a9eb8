// The two-hand development set (synthtwohands_dev, synth_two_hands.h): the test set's four
// kinds of scene on palm paths of their own, synthdev's subjects 2 (left) and 5 (right) in
// synthdev's procedural motion, walls drawn per sequence as synthdev's, noise streams of
// their own.
#include <algorithm>

#include "datasets/synth/procedural_motion.h"
#include "datasets/synth/synth_two_hands.h"

namespace handtrack::datasets {
namespace {

// Noise streams apart from synthdev's (0-5), synthdexter's (0-6) and synthtwohands' (100-103).
constexpr int kSequenceIndexBase = 200;

struct DevHand {
  const char* theme;  // MotionThemes()
  std::vector<PathKey> path;
};

struct DevScenario {
  const char* name;
  const char* description;
  int frames;
  DevHand left, right;
  bool ball_in_right_hand = false;
};

// As the test set's (synth_two_hands.cc): a right hand on the image's left (x < 0), a left
// hand on its right, both palms towards the camera at rest, thumbs inwards; other keys.
const std::vector<DevScenario>& DevScenarios() {
  using V = Eigen::Vector3d;
  static const std::vector<DevScenario> kScenarios = {
      {"sidebyside",
       "side by side throughout, the palms 270-290 mm apart",
       410,
       {"waves",
        {{0, V(140, -5, 400)}, {0.3, V(135, 10, 380)}, {0.7, V(145, 0, 410)}, {1, V(140, 5, 390)}}},
       {"spreads",
        {{0, V(-135, 0, 385)},
         {0.4, V(-140, 10, 405)},
         {0.8, V(-130, -5, 380)},
         {1, V(-140, 5, 395)}}}},
      {"approach",
       "side by side, then approaching until the hands touch and overlap a little, then apart",
       390,
       {"counting",
        {{0, V(135, 0, 400)}, {0.3, V(55, 5, 400)}, {0.55, V(50, 0, 395)}, {1, V(130, 5, 405)}}},
       {"pinches",
        {{0, V(-130, 0, 405)},
         {0.3, V(-55, 0, 400)},
         {0.55, V(-50, 5, 405)},
         {1, V(-125, 0, 400)}}}},
      {"crossing",
       "crossing in depth: the right hand (palm at 355-365 mm) passes in front of the left "
       "(470-480 mm), occluding part of it, and back",
       400,
       {"fists",
        {{0, V(120, 0, 470)}, {0.4, V(-40, 5, 480)}, {0.65, V(-40, 5, 480)}, {1, V(125, 0, 470)}}},
       {"mixed",
        {{0, V(-125, 5, 360)}, {0.4, V(45, 0, 355)}, {0.65, V(45, 0, 355)}, {1, V(-120, 5, 365)}}}},
      {"ball",
       "the right hand holds a 68 mm ball against its palm; the left hand comes close and goes",
       380,
       {"spreads",
        {{0, V(125, 5, 415)}, {0.4, V(45, 0, 420)}, {0.65, V(45, 0, 420)}, {1, V(120, 5, 410)}}},
       {"fists", {{0, V(-95, 5, 385)}, {0.5, V(-70, 0, 375)}, {1, V(-90, 5, 390)}}},
       true},
  };
  return kScenarios;
}

}  // namespace

TwoHandSet SynthTwoHandsDevSet(const SynthTwoHandsOptions& options) {
  TwoHandSet set;
  set.dataset = "synthtwohands_dev";
  set.role = "development";
  set.motion =
      "procedural (datasets/synth/procedural_motion.h, synthdev's), not Dexter 1's: each "
      "hand's rotation and fingers; its translation a scripted path plus 0.3 of the motion's "
      "own about its mean; the left hand the mirrored motion";
  set.left_subject = kTwoHandsDevLeftSubject;
  set.right_subject = kTwoHandsDevRightSubject;
  set.sequence_index_base = kSequenceIndexBase;
  const SubjectHand left_subject = MakeSubject(SubjectMeasurementsOf(kTwoHandsDevLeftSubject));
  const SubjectHand right_subject = MakeSubject(SubjectMeasurementsOf(kTwoHandsDevRightSubject));
  const auto& scenarios = DevScenarios();
  for (size_t s = 0; s < scenarios.size(); ++s) {
    const DevScenario& scenario = scenarios[s];
    MotionOptions motion;
    motion.frames =
        options.max_frames >= 0 ? std::min(options.max_frames, scenario.frames) : scenario.frames;
    // Seeds of their own: synthdev's motion and walls use seed * 7919 + 0..5.
    const uint64_t scene_seed = options.seed * 7919 + kSequenceIndexBase + 10 * s;
    auto hand_motion = [&](const SubjectHand& subject, const DevHand& hand, uint64_t seed) {
      motion.theme = hand.theme;
      return HandMotion{ProceduralMotion(subject, motion, seed),
                        {{"theme", hand.theme}, {"motion_seed", seed}}};
    };
    TwoHandScene scene;
    scene.name = scenario.name;
    scene.description = scenario.description;
    scene.left_path = scenario.left.path;
    scene.right_path = scenario.right.path;
    scene.left = hand_motion(left_subject, scenario.left, scene_seed);
    scene.right = hand_motion(right_subject, scenario.right, scene_seed + 1);
    scene.ball_in_right_hand = scenario.ball_in_right_hand;
    NoiseRng wall(scene_seed ^ 0xA11ull);
    scene.wall_normal = {0.2 * wall.Uniform() - 0.1, 0.2 * wall.Uniform() - 0.1, 1.0};
    scene.wall_offset_mm = 750 + 250 * wall.Uniform();
    set.scenes.push_back(std::move(scene));
  }
  return set;
}

}  // namespace handtrack::datasets
