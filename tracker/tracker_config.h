// Every setting of the tracker, with the project's defaults (eval/configs/paper.json sets
// the paper's). Each field has a dotted key (e.g. "weights.col") through
// ForEachConfigField, which the eval layer uses to read and write config files and to run
// sweeps; Check() validates ranges.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "tracker/energy_terms.h"

namespace handtrack {

struct PreprocessOptions {
  double near_mm = 150;  // range cut
  double far_mm = 600;
  int median_size = 3;  // median filter window (odd); 1 = off
  // A node is a leaf when its depth spread is below quadtree_c_mm (20 mm, as the method's
  // summary); root cells are max_leaf_px wide, first_frame_max_leaf_px on the first frame
  // (0 = the same; neither stated in the paper, whose row keeps 16 for both); nodes of
  // min_leaf_px are leaves whatever their spread. 8 px roots on the tracked frames draw the
  // hand's flat parts and outline with smaller Gaussians, at about the same frame time: on
  // synthdev's four draws (jittered, 4 seeds each) 10.96 mm against 12.07 with 16, on four
  // fresh draws (make sweep-dev-check) 10.09 against 11.29 (8 px on the first frame too:
  // 11.35 and 9.97, the two-hand development sets 20.56 against 20.91 mm; c 12.5 mm: 10.42
  // and 11.08; 4 px roots 9.70-9.99 on the four draws, a median frame 25% slower). The
  // first frame keeps 16 px: with 8 its fit of the hand's length was 5.6% off in the mean
  // against 3.6% (tests/user_model_test.cc's ceiling 5%) and the NYU real frame was fitted
  // palm away, though the SR300 frames' mask IoU rose from 0.555 to 0.635 (README).
  double quadtree_c_mm = 20;
  int max_leaf_px = 8;
  int first_frame_max_leaf_px = 16;
  int min_leaf_px = 2;
  // Data further than this past the wrist of the predicted pose (along the forearm) is
  // dropped; <= 0 keeps the forearm.
  double forearm_cut_mm = 40;
  // > 0: after the median, only the largest connected region of valid pixels is kept
  // (neighbours connected when their depths differ by less than this; largest_component.h),
  // for real scenes with other surfaces in range. 0 = off, the default: the paper does
  // not do it and synthdexter has nothing else in range.
  double component_step_mm = 0;
  // An experiment of sensitivity, not of tracking: > 0 moves the depth of every quadtree
  // leaf's Gaussian by up to this much (mm), a fixed pattern of jitter_seed (after the
  // leaves are chosen, so that it does not decide a cell whose depth spread is exactly
  // quadtree.c_mm, as integer-mm depths often have). A tracker whose figures change much
  // with 0.01 mm (far below any sensor's noise) is chaotic there: differences of that
  // size between configs are not their settings'.
  double jitter_mm = 0;
  int jitter_seed = 1;

  // Empty when valid, else a message naming the key and the bad value.
  std::optional<std::string> Check() const;
};

struct ObjectiveOptions {
  // Each term of E, by kEnergyTerms' order (energy_terms.h): on or off (terms.<key>) and
  // its weight (weights.<key>; the paper's by default).
  std::array<TermSetting, kNumEnergyTerms> terms = DefaultTermSettings();
  // The term of this key; throws std::out_of_range when there is none.
  TermSetting& term(std::string_view key) { return terms.at(TermIndex(key)); }
  const TermSetting& term(std::string_view key) const { return terms.at(TermIndex(key)); }
  // Caps each image Gaussian's contribution to E_sim at its self-overlap (see objective.h).
  bool sim_clamp = false;
  // Subtracts the model's own projected overlap: E_sim = (2 E(C_I,C_h) - E(C_h,C_h)) / E(C_I,C_I).
  // Without it the optimum of E_sim is biased even on noise-free renderings of the model
  // itself (each model Gaussian is drawn towards dense data: fingertips inwards, fingers
  // together); see objective.h.
  bool sim_model_self_term = true;
  // Dangling-part penalty: a model Gaussian whose 1-sigma sphere is more than dan_near_mm
  // from the nearest data point starts to pay; quadratic up to dan_far_mm (where it
  // reaches 1), linear beyond.
  double dan_near_mm = 10;
  double dan_far_mm = 30;
  // E_col uses every sigma times this (see objective.h).
  double collision_sigma_scale = 0.5;
  // E_smo adds angle second differences in rad and translation ones in mm times this.
  double smo_translation_per_mm = 0.01;
  // E_tip (tip_term.cc, tip_extrema.h): up to tip_candidates fingertip candidates a frame
  // (one per finger and one more), each at least tip_min_geodesic_mm along the surface from
  // the palm and from the others (a short finger's length); a candidate within a model
  // Gaussian's sigma + tip_explained_mm is explained, and an unexplained one pulls the
  // nearest fingertip, by (gap / tip_reach_mm)^2 up to tip_reach_mm and no more beyond.
  int tip_candidates = 6;
  double tip_min_geodesic_mm = 50;
  double tip_explained_mm = 5;
  double tip_reach_mm = 30;

  // Empty when valid, else a message naming the key and the bad value.
  std::optional<std::string> Check() const;
};

struct OptimizerOptions {
  int iterations = 10;              // gradient-ascent iterations per frame (the paper's 10)
  int first_frame_iterations = 60;  // from the rest-pose initialisation
  double alpha = 0.5;               // start from theta(t-1) + alpha (theta(t-1) - theta(t-2))
  // Until converged (per-parameter steps): a tracked frame goes on past `iterations`, up to
  // max_iterations, while its best E still rises by more than converge_tol (E's units: a
  // tracked frame's E_sim is about 0.5-1) over the last 3 iterations. 0 = a fixed count.
  // On synthdev's four draws (jittered, 4 seeds each) 12.47 mm against 13.32 with a fixed
  // 10, in a mean of 16 iterations and 1.76 ms a frame against 1.37 (a fixed 20: 12.42 mm,
  // 2.13 ms; up to 40: 12.70 mm).
  int max_iterations = 30;
  double converge_tol = 1e-3;
  // Rest-pose hypotheses (first frame, recovery) with the back of the hand towards the
  // camera besides the palm-towards ones; doubles their number. Off by default: Dexter 1
  // shows the palm.
  bool palm_away_hypotheses = false;
  // An experiment of recovery: the first frame starts from a fixed, deliberately wrong
  // pose (the rest pose at the optical axis, 400 mm away, turned 90 degrees in the image)
  // instead of the hypotheses on the hand blob; the user model is fitted from there.
  bool wrong_start = false;
  // Initial step lengths: of each parameter in its group (per-parameter steps), or of each
  // group along its normalised gradient (per_parameter_steps = false).
  double step_translation_mm = 4.0;
  double step_global_rotation_rad = 0.05;
  double step_finger_rad = 0.15;
  // false: one step length for all, each group along its normalised gradient, steps that
  // make E worse undone; true: a step length per parameter along the sign of its
  // derivative (Rprop-like), grown while the sign holds and shrunk when it flips.
  bool per_parameter_steps = true;
  double step_grow = 1.2;
  double step_shrink = 0.5;
  // Per-parameter steps: each frame starts from the steps the last frame ended with,
  // clamped to [carry_floor, 1] x the initial steps, instead of the initial steps (a
  // parameter that has settled starts small, one that moves keeps its pace); the first
  // frame and a re-initialisation start from the initial steps. On the development data
  // 0.3-0.5 mm better than without, and recovery tried on 27% of frames instead of 30%.
  // A floor of 0.25 was better still there, but on TrackerTest.RecoversFromAWrongFirstPose
  // the error then creeps from 12 to 25 mm over the 9 frames after the recovery.
  bool carry_steps = true;
  double carry_floor = 0.5;
  // > 0, with the convergence rule (max_iterations > iterations): a tracked frame's
  // iterations (from the prediction) by L-BFGS with this many correction pairs
  // (lbfgs_ascent.h), each direction capped at lbfgs_max_step base steps in any
  // parameter, starting from the last tracked frame's pairs (with step.carry; emptied by
  // a re-initialisation or a refit). The first frame, the user-model fit, the second look,
  // recovery and a fixed count of iterations keep the rule above. 0 = off.
  // On synthdev's four draws (jittered, 4 seeds each) 12.07 mm against 12.51, better on
  // 4 of 4, in a mean of 12.4 iterations a frame against 16.2 (median frame 0.55 against
  // 0.64-0.72 ms); on four fresh draws (make sweep-dev-check) 11.29 against 11.51. 3 and 12
  // pairs: 12.19 and 12.33; lbfgs_max_step 1 and 4: 11.97 and 12.50. Without the carried
  // pairs: 12.04 mm, but on the tests' painted motion (TrackerTest.FollowsAKnownMotion) it
  // ended at a lower E than the per-parameter rule and drifted to 17 mm. On every run
  // (first frame, recovery...) 12.01 mm, but the real sequence bar_red's frames with
  // visible mask IoU >= 0.6 fell from 38.9% to 6.7%. With a fixed count its line searches'
  // evaluations count against it, and on the tests' painted bent hands
  // (RecoveryTriesTheLastPoseThatRaisedNoAlarm) it held the pose worse than the rule above.
  int lbfgs_memory = 6;
  double lbfgs_max_step = 2;

  // Empty when valid, else a message naming the key and the bad value.
  std::optional<std::string> Check() const;
};

struct UserFitOptions {
  bool enabled = true;
  double min_scale = 0.8;  // range searched for each of the four scales
  // 1.35: the sigma scale sat at the old 1.2 on every synthdev sequence; on synthdev
  // 13.25 -> 12.41 mm (seed 2: 16.09 -> 14.79).
  double max_scale = 1.35;
  int candidates = 9;  // values tried per scale and round
  int rounds = 2;
  int iterations_per_candidate = 10;  // pose iterations before the candidates are compared
  // Candidates compared by E, as the paper does, instead of by the silhouette IoU of
  // model and data (user_model_fit.h says why IoU is the default).
  bool compare_by_energy = false;
  // A fifth scale after the four: the digits' lengths alone (UserScales::fingers), over the
  // same range, for a hand whose fingers are long or short for its palm. Not the default:
  // on the four draws of synthdev, jittered with 4 seeds each (make sweep-dev), 13.18 mm
  // against 13.32, better on 3 of 4 but within the spread; the plain runs 12.91 against
  // 12.55. Nor does it recover the subjects' measurements better: the hand length's mean
  // error 3.9% against 4.2%, the palm's length 7.8% against 8.5% short (report.md's "User
  // model against the subject"): a silhouette does not show where the fingers begin.
  bool finger_length = false;
  // > 1: after the first frame's fit, every frame_spacing-th tracked frame (those where
  // recovery was not tried) is kept, from the first frame on, and when `frames` are kept
  // the model is refitted over them all, from the first fit's scales; a
  // re-initialisation before then discards the kept frames (the first fit, or some of
  // them, may have been made at a wrong pose). 1: the first frame's fit only, the paper's.
  // Not the default: on synthdev 4 frames 10 apart were worse (12.41 -> 13.02 mm; seed 2
  // 14.79 -> 15.94): compared by silhouette IoU over tracked frames the lengths shrink.
  int frames = 1;
  int frame_spacing = 10;
  // A re-initialisation before any frame has looked tracked (every frame since the first
  // raised an alarm: the first fit was made at a wrong pose) fits the model again, afresh,
  // at the re-initialised pose. On synthdev's wrong_start row (4 draws x 2 jitter seeds)
  // 15.58 mm against 18.17, on four fresh draws 14.45 against 18.59, better in all 16
  // runs; the default row is unchanged there (no such re-initialisation). Refitting after
  // any re-initialisation in the first 60 frames: the wrong start 14.89 mm, but the
  // default 13.15 against 12.51 (4 draws x 4 seeds): an early re-initialisation of a good
  // track is made at a pose worse than the first frame's.
  bool refit_if_never_tracked = true;

  // Empty when valid, else a message naming the key and the bad value.
  std::optional<std::string> Check() const;
};

inline constexpr int kMaxHypothesisTurns = 5;
inline constexpr int kMaxHypothesisShifts = 5;

struct RecoveryOptions {
  bool enabled = true;
  double sim_ratio = 0.6;  // lost when E_sim < this x its median over the last frames,
  double iou_drop = 0.04;  // or the silhouette IoU falls this much below its median
  int window = 15;         // frames in that median
  // or, whatever the history, the silhouette IoU is below this: a track that went wrong
  // from the start has no good past to fall from.
  double min_iou = 0.5;
  // or E_col (self-collision, relative to the model's self-overlap) is above this: fingers
  // in each other, what a model whose fingers sit one place over from the data's leaves
  // (a failure with a good silhouette, which the IoU and E_sim triggers miss). 0 = off.
  // On synthdev, of the frames over 25 mm that tried no recovery 79% had E_col > 0.004,
  // of the frames under 25 mm 2.9%. Chosen with iou_drop on the four draws of synthdev
  // (make sweep-dev): mean 13.31 mm, recovery tried on 18.3% of frames (0.03, off);
  // 12.94, 13.5% (0.04, off); 12.55, 15.2% (0.04, 0.005), better on each of the four;
  // max_col 0.004 / 0.006 / 0.008 with 0.04: 12.76 / 12.77 / 12.99.
  double max_col = 0.005;
  // The re-initialisation's rest-pose hypotheses (the first frame always uses them all):
  // in-plane turns about the blob's principal axis, 1 = along the axis only (0 deg), up
  // to kMaxHypothesisTurns (0, -20, 20, -40, 40 deg); and shifts of each, 2 = none and
  // 25 mm towards the fingers, 3 also 15 mm across, up to kMaxHypothesisShifts (also 25 mm
  // back and 15 mm across the other way). 2, not 3, with the second look: on synthdev
  // (seed 1 / 2) 11.72 / 13.34 mm against 11.47 / 14.32, a recovery frame 11% faster (one
  // candidate fewer of four).
  int turns = 1;
  int shifts = 2;
  // Two more candidates: the tracked pose moved this far across the hand (mm, along the
  // hand's x) one way and the other, each finger taking the articulation of its neighbour
  // on that side, for a model whose fingers sit one place over from the data's (what
  // max_col catches). 0 = none. Not the default: on the four draws of synthdev at 18,
  // 12.39 mm against 12.55, failed frames 1181 against 1294, better on 3 of 4, but its
  // neighbours are worse than none: 12 / 15 / 21 / 24 mm give 13.28 / 13.00 / 13.20 /
  // 12.84 (make sweep-dev PARAMS="recovery.finger_shift_mm=0,12,15,18,21,24"), so 18's
  // gain is noise; the other pairing (each finger taking the neighbour on the far side)
  // was worse, 12.90.
  double finger_shift_mm = 0;
  // Two more candidates: the last pose that raised no alarm (a hand lost over several
  // frames keeps trying, and the pose it had before is nearer than a rest pose), and its
  // finger articulation on the blob's first rest-pose hypothesis. On synthdev's four draws
  // (jittered, 4 seeds each) 12.51 mm against 12.69, better on 4 of 4; on four fresh
  // draws (make sweep-dev-check) 11.50 against 11.90, 4 of 4. Either candidate alone:
  // 12.52 and 12.58; the articulation on every rest-pose hypothesis: 12.64.
  bool last_good = true;
  // The candidates compete on a mixture of the frame whose quadtree stops at leaves this
  // big (pixels; quadtree.min_leaf_px = as fine as the tracking mixture). 8 gives about
  // a third of the Gaussians, and an E and gradient about 60% as costly.
  int min_leaf_px = 8;
  // A frame that looks lost first gets this many more iterations from its tracked pose
  // (its steps carried on), taken when it then no longer looks lost; otherwise the
  // hypotheses are tried from the frame as it was. 0 = none. Most alarms are of
  // frames that 10 iterations leave short of the data. On synthdev (seed 1 / seed 2; 3 shifts):
  // 0: 12.41 / 15.15 mm, recovery tried on 27.1 / 29.2% of frames; 10: 12.36 / 14.38 mm,
  // 19.9 / 21.8%; 20: 11.47 / 14.32 mm, 18.5 / 20.0%. (Always keeping the longer run was
  // as good on synthdev, but a wrong pose it reaches then competes in the recovery, and
  // TrackerTest.FollowsAKnownMotion ends 18.7 mm off on a frame it now tracks in 13.5.)
  // With L-BFGS tracked frames and 8 px roots 0 is as accurate on every development set
  // and cuts the p95 frame by a fifth (README, "Nor ... a second look"): the default. The
  // fixed-count configs (two_hands.json, right_hand.json, left_hand.json) set 20: a fixed
  // 10 iterations leave more frames short of the data.
  int second_look_iterations = 0;
  // > 0: the recovery candidates race. Each gets this many iterations on the coarse
  // mixture, then only the race_keep with the highest E go on to optimizer.iterations (their
  // steps carried on); 0, or at least optimizer.iterations: every candidate gets
  // optimizer.iterations. The two-hand configs race 5 and keep 2 (two_hands.json): on the
  // two-hand development set and its second draw 20.30 mm against 21.33, better on both.
  // Not the default (README, "The recovery candidates race"): on synthdev's four draws x 4
  // jitter seeds 10.95 against 10.95 mm and the p95 frame 1.53 against 1.77 ms, but 10.80
  // against 10.50 over synthdev's 8 jitter seeds and 14.97 against 14.81 on each hand alone
  // of the two-hand set; 3 and 2 lost a fresh draw's sequence for good; keeping 1, worse.
  int race_iterations = 0;
  int race_keep = 2;

  // Empty when valid, else a message naming the key and the bad value.
  std::optional<std::string> Check() const;
};

// A held object found on the first frame (held_object.h), one hand only.
struct HeldObjectOptions {
  // The data no model Gaussian explains within this distance of the palm's centre (mm;
  // 0 = off) and more than front_mm in front of its inner side. On the development set's
  // right hand holding a ball alone (synthtwohands_dev_alone's ball_right, right_hand.json)
  // 34.00 mm against 39.60 over its plain run and 4 jitter seeds, better on 4 (radius
  // 70 / 110: 38.21 / 35.92; front_mm 15 / 35: as 25). None is found on any other
  // sequence of synthdev's 8 draws, its mirror image or synthtwohands_dev_alone, whose
  // figures are unchanged, nor on the real sequences.
  double radius_mm = 90;
  double front_mm = 25;
  // ... and only when those data cover this much (mm^2, each image Gaussian its quadtree
  // cell's): a stray leaf or two is not an object.
  double min_area_mm2 = 400;
  // ... and only at a first fit whose silhouette IoU is at least this: a fit gone wrong
  // leaves hand data unexplained, which would become an object. On the development sets'
  // first frames the fitted hands had 0.63-0.82, the wrong_start rows' 0.26-0.56.
  double min_iou = 0.6;

  // Empty when valid, else a message naming the key and the bad value.
  std::optional<std::string> Check() const;
};

// Which hands are tracked (tracker.h, two_hand_tracker.h).
struct HandsOptions {
  // 1, or 2: a right and a left hand at once (TwoHandTracker; `side` is then not read).
  int count = 1;
  std::string side = "auto";  // "right", "left" or "auto": decided from the data
  // auto: frames with a hand over which both sides are compared. On synthdev and its
  // mirror image the smallest margin of E_sim was 5% over 10 frames, 13% over 30.
  int side_frames = 30;
  // Two hands: each tracked frame, a hand's Gaussians hidden behind the other hand (at the
  // predicted poses) weigh less in E_sim and E_dan (OcclusionWeights, other_hand.h). On
  // synthtwohands_dev: right / left 20.78 / 18.60 mm against 21.76 / 21.56 without, the left
  // hand behind the right on crossing's overlap frames 45.4 against 60.3 mm.
  bool occlusion = true;

  // Empty when valid, else a message naming the key and the bad value.
  std::optional<std::string> Check() const;
};

struct TrackerConfig {
  HandsOptions hands;
  PreprocessOptions preprocess;
  ObjectiveOptions objective;
  OptimizerOptions optimizer;
  UserFitOptions user_fit;
  RecoveryOptions recovery;
  HeldObjectOptions held;

  // Empty when valid, else a message naming the key and the bad value: each struct's
  // Check(), then what relates them.
  std::optional<std::string> Check() const;
};

using ConfigValue = std::variant<double*, int*, bool*, std::string*>;

// Calls fn(key, pointer) for every field, in a fixed order.
void ForEachConfigField(TrackerConfig& config,
                        const std::function<void(std::string_view, ConfigValue)>& fn);

// Sets one field from its text ("0.5", "10", "true", "left"); false when the key is unknown,
// throws std::invalid_argument when the value does not parse.
bool SetConfigField(TrackerConfig& config, std::string_view key, std::string_view value);

}  // namespace handtrack
