// One hand of a known side, tracked frame by frame: what Tracker (tracker.h) runs once
// per hand. Deterministic (the same frames and config give bit-identical poses), no I/O,
// no global state.
//
// Per frame: preprocess (range cut, median, quadtree mixture), then 10 iterations of
// gradient ascent on E from theta(t-1) + alpha (theta(t-1) - theta(t-2)).
// First frame with a hand: open-hand rest poses placed on the hand blob (fingers towards
// the blob's upper end along its principal axis, palm towards the camera, and with
// init.palm_away also away from it; a few in-plane rotations and shifts of it), the best
// by E after a few iterations, more iterations (with init.palm_away the best of each side,
// and of the two the higher E after those: BestFacing), then the user-specific model fit,
// then the same iterations with the fitted model. A frame without a hand in range keeps the last
// pose and is marked lost. With preprocess.component_step_mm > 0 every frame's data is
// first reduced to its largest connected surface (largest_component.h).
#pragma once

#include <array>
#include <deque>
#include <optional>
#include <vector>

#include "tracker/depth_image.h"
#include "tracker/failure_detector.h"
#include "tracker/gradient_ascent.h"
#include "tracker/held_object.h"
#include "tracker/lbfgs_ascent.h"
#include "tracker/objective.h"
#include "tracker/preprocess.h"
#include "tracker/tracker_config.h"
#include "tracker/user_model_fit.h"

namespace handtrack {

struct FrameDiagnostics {
  ObjectiveTerms terms;
  int iterations = 0;
  int accepted_steps = 0;
  int image_gaussians = 0;
  double silhouette_iou = 0;  // model against data silhouette (silhouette.h), forearm cut
  double preprocess_ms = 0;
  double optimize_ms = 0;  // includes the user-model fit on the first frame
  bool lost = false;       // no hand in range: the pose was held
  // The failure triggers the tracked pose raised (failure_detector.h's AlarmBit), before
  // any second look; 0 when it did not look lost or recovery is off.
  uint8_t alarms = 0;
  bool recovery_tried = false;  // the frame looked lost and the hypotheses were tried
  // ... and the winner on the coarse mixture (a rest-pose hypothesis, or the tracked pose
  // re-optimised without the motion prior) beat the tracked pose's E_sim there with no
  // lower silhouette IoU: it is refined on the full mixture and taken, the history reset.
  bool reinitialised = false;
  bool user_model_refitted = false;  // the model was refitted here (user_fit.frames > 1 or
                                     // user_fit.refit_if_never_tracked)
  bool side_decided = false;         // hands.side = auto decided the side on this frame (tracker.h)
};

struct FrameOutput {
  HandSide side = HandSide::kRight;  // of the model that theta poses
  HandPose theta;
  std::array<Eigen::Vector3d, kNumFingers> fingertips_in_camera;  // thumb..little, model surface
  FrameDiagnostics diagnostics;
};

// With two hands (tracker.h): what one hand's step is told of the other, held fixed there.
struct OtherHandInFrame {
  OtherHand gaussians;                 // posed: the objective's cross terms (other_hand.h)
  Eigen::Isometry3d camera_from_palm;  // its forearm is cut too (within kTwoHandCutRadiusMm)
  std::vector<uint8_t> silhouette;     // its model's: not this hand's data (blob, IoU)
};

// With two hands each forearm cut takes only data within this distance of that forearm's
// axis (preprocess.h), so that it leaves the other hand alone.
inline constexpr double kTwoHandCutRadiusMm = 60;

// The part of the shared frame a hand is fitted to: the image Gaussians (PartInBox) and
// the other hand's Gaussians (OtherHandInBox) in the bounding box of its predicted model's
// silhouette grown by this times the box's size on each side (for a hand some 80 px
// wide, 40 px: 2.5 times the sigma of a pair of a model and a root-leaf Gaussian, whose
// overlap is 3% of its peak there and falls fast beyond). The rest adds little to E but
// time. Recovery, whose candidates lie anywhere on the blob, takes the box around them all.
inline constexpr double kNearPartGrowth = 0.5;

// With two hands, once both track: the frame prepared once for both (two_hand_tracker.cc):
// filtered, both forearms cut at their predicted wrists (within kTwoHandCutRadiusMm of
// their axes), its mixture and its data silhouette. Each hand takes the part of the
// mixture near its own predicted model (kNearPartGrowth), with the part's own E_sim
// normaliser (PartNormaliser::kOwn).
struct SharedFrame {
  DepthImage filtered;  // range cut and median filter only: where a hand's recovery starts
  ImageMixture image;
  std::vector<uint8_t> silhouette;
};

// Cuts the forearm of `model` posed at theta off `filtered` (preprocess.h's CutForearm at
// its wrist, along its palm's axis).
void CutForearmOf(const HandModel& model, const HandPose& theta, const CameraIntrinsics& camera,
                  double margin_mm, double max_radius_mm, DepthImage& filtered);

// One frame at a time.
class HandTracker {
 public:
  // Throws std::invalid_argument when the config or the camera fails its Check(). The
  // config's hands.side is not read: `side` is this tracker's.
  HandTracker(const CameraIntrinsics& camera, const TrackerConfig& config, HandSide side);

  // Throws std::invalid_argument when the frame's size is not the camera's. With `other`,
  // the other hand of two takes part in the objective, its forearm is cut, and its
  // silhouette's data are neither searched for this hand's blob nor counted in its IoU.
  // With `shared` (and `other`), a tracked frame's data are the shared frame's part near
  // this hand's prediction (kNearPartGrowth); the hand filters the frame itself only when it
  // needs it (a blob search: recovery).
  FrameOutput Step(const DepthImage& depth, const OtherHandInFrame* other = nullptr,
                   const SharedFrame* shared = nullptr);

  // The pose predicted for the next frame from the last two (once initialised).
  HandPose Predict() const;

  // Two hands: on the first frame with a hand only the data inside this mask (row-major,
  // 1 = this hand's) are seen.
  void SetFirstFrameMask(std::vector<uint8_t> mask) { first_frame_mask_ = std::move(mask); }
  bool initialised() const { return initialised_; }

  // Starts the first frame from this pose instead of the rest-pose hypotheses (for
  // experiments: recovery from a wrong start, or an initial pose given by the user).
  void SetInitialPose(const HandPose& theta) { initial_pose_ = theta; }

  const UserScales& scales() const { return scales_; }
  const HandModel& model() const { return model_; }
  double user_fit_ms() const { return user_fit_ms_; }
  // Of the held object found on the first frame (held_object.h); 0 = none.
  int held_object_gaussians() const { return static_cast<int>(held_.sigma_mm.size()); }

 private:
  // Rest-pose hypotheses on the hand blob: `turns` in-plane turns about its principal
  // axis (1 to kMaxHypothesisTurns) times `shifts` shifts (1 to kMaxHypothesisShifts),
  // times 2 with init.palm_away.
  std::vector<HandPose> InitialPoses(const DepthImage& filtered, int turns, int shifts) const;
  FrameOutput Output(const HandPose& theta, FrameDiagnostics diagnostics) const;

  // A frame's data as this hand sees them.
  struct FrameData {
    const DepthImage* depth = nullptr;  // the frame as given
    const OtherHandInFrame* other = nullptr;
    const SharedFrame* shared = nullptr;       // two hands, both tracking: the frame filtered once
    bool filtered = false;                     // filtered_ holds this frame: Filtered
    double cut_radius_mm = 0;                  // of the forearm cuts (two hands: finite)
    bool first_frame_masked = false;           // two hands, first frame: only this hand's region
    const DepthImage* blob_source = nullptr;   // where the blob is searched: BlobSource
    std::vector<HandPose> hypotheses;          // the first frame's start hypotheses
    HandPose predicted;                        // or the first of them
    PixelBox near;                             // two hands, both tracking: kNearPartGrowth
    ImageMixture image;                        // cut at the predicted wrist
    std::vector<uint8_t> silhouette;           // of the image's data (two hands: not the other's)
    OtherHand near_other;                      // the other hand's Gaussians in `near`, or
                                               // of one hand its held object, posed
    std::vector<double> in_view;               // hands.occlusion: of this hand, at `predicted`
    std::vector<Eigen::Vector3d> tip_extrema;  // E_tip's candidates (tip_extrema.h)
  };
  // The stages of Step: preprocessing (the filtered frame, in filtered_), the first
  // frame's start hypotheses or the prediction from the last two poses, the first frame's
  // initialisation with the user-model fit, recovery when the frame looks lost, the
  // multi-frame refit, and what the next frame remembers of this one.
  FrameData PrepareData(const DepthImage& depth, const OtherHandInFrame* other,
                        const SharedFrame* shared);
  // The objective of the frame's data: with two hands the other hand in it (once both
  // track, its part near this hand's prediction, and, with hands.occlusion, this hand's
  // share in view at its prediction: kept in data).
  ObjectiveContext Context(FrameData& data) const;
  // Where this hand's blob is searched (rest-pose hypotheses): the filtered frame, with
  // two hands without the other hand's silhouette; made when first needed.
  const DepthImage& BlobSource(FrameData& data);
  std::vector<HandPose> StartHypotheses(const DepthImage& blob_source) const;
  // The frame filtered as this hand sees it (range, median, the other hand's forearm cut;
  // on the first frame of two hands only this hand's region), in filtered_; made once per
  // frame, when first needed, from the shared frame's filtering when there is one.
  const DepthImage& Filtered(FrameData& data);
  double IoU(const HandPose& theta, const FrameData& data) const;  // model against data
  AscentResult Initialise(ObjectiveContext& ctx, const std::vector<HandPose>& hypotheses,
                          const FrameData& data);
  // A frame that looks lost, iterated recovery.second_look_iterations more from its
  // tracked pose: true, and the longer run in result, when it no longer looks lost.
  bool SecondLook(const ObjectiveContext& ctx, const FrameData& data, AscentResult& result,
                  FrameDiagnostics& diag) const;
  void Recover(const ObjectiveContext& ctx, FrameData& data, AscentResult& result,
               FrameDiagnostics& diag);
  void RefitWhenDue(ObjectiveContext& ctx, const FrameData& data, AscentResult& result,
                    FrameDiagnostics& diag);
  // user_fit.refit_if_never_tracked: after this frame's re-initialisation, when no frame
  // before it looked tracked.
  void RefitIfNeverTracked(ObjectiveContext& ctx, const FrameData& data, AscentResult& result,
                           FrameDiagnostics& diag);
  // Takes the fit's model and tracks the frame again from the fit's pose.
  void AdoptFit(const UserFitResult& fit, ObjectiveContext& ctx, const FrameData& data,
                AscentResult& result, FrameDiagnostics& diag);
  // The held object of a fit at theta (held_object.h), when its silhouette IoU (`iou`,
  // IoU(theta, data)) is at least held.min_iou; else none.
  void FindHeld(const HandPose& theta, double iou, const FrameData& data);
  void Remember(const HandPose& theta, const FrameDiagnostics& diag, bool first_frame_masked);
  // The filtered image with the forearm cut at wrist_pose's wrist (when enabled), into out.
  // With two hands (cut_radius_mm finite) only near the forearm's axis.
  void CutAtWrist(const DepthImage& filtered, const HandPose& wrist_pose, DepthImage& out,
                  double cut_radius_mm) const;
  // The hypothesis that reaches the highest E after optimizer.iterations iterations. With
  // race_iterations > 0, only the race_keep best after race_iterations go on.
  struct Winner {
    AscentResult result;
    size_t index = 0;  // in the hypotheses
  };
  Winner BestHypothesis(const ObjectiveContext& ctx, const std::vector<HandPose>& hypotheses,
                        int race_iterations = 0, int race_keep = 0) const;
  // With init.palm_away, the first frame's two sides of the hand compete after
  // first_frame_iterations, not after a few: the best hypothesis of each facing iterated
  // that long, the one with the higher E (nullopt without palm_away).
  std::optional<AscentResult> BestFacing(const ObjectiveContext& ctx,
                                         const std::vector<HandPose>& hypotheses) const;
  // recovery.finger_shift_mm's two candidates: theta moved across the hand one way and
  // the other, each finger (index..little) with its neighbour's articulation on that side.
  std::array<HandPose, 2> FingerShifted(const HandPose& theta) const;
  // The failure triggers (failure_detector.h) a frame tracked to `result` raises.
  uint8_t Alarms(const ObjectiveContext& ctx, const AscentResult& result, double iou) const;
  // The model of `scales`, also in ctx.
  void SetUserModel(const UserScales& scales, ObjectiveContext& ctx);
  // Whether this tracked frame joins the frames of the refit (user_fit.frames > 1); a
  // re-initialisation empties them first.
  bool KeepForRefit(const FrameDiagnostics& diag);

  CameraIntrinsics camera_;
  TrackerConfig config_;
  UserScales scales_;
  HandModel model_;
  double model_self_overlap_ = 1;
  double user_fit_ms_ = 0;
  bool initialised_ = false;
  std::optional<HandPose> initial_pose_;
  std::vector<uint8_t> first_frame_mask_;
  bool refit_pending_ = false;            // user_fit.frames > 1 and not yet refitted
  std::vector<UserFitFrame> fit_frames_;  // kept for the refit
  int frames_since_fit_frame_ = 0;
  std::vector<HandPose> history_;  // the last two poses, newest last
  // A frame since the first raised no alarm, or the never-tracked refit was made (once).
  bool tracked_once_ = false;
  std::optional<HandPose> last_good_;      // the last pose that raised no alarm
  HeldObject held_;                        // one hand only: found on the first frame
  std::optional<HandPose> carried_steps_;  // step.carry: the last tracked frame's steps
  std::deque<LbfgsPair> carried_pairs_;    // step.lbfgs_memory: the last tracked frame's
  FailureDetector detector_;               // of the last tracked frames
  // Per-frame images, kept only so that their storage is reused (no state between frames).
  DepthImage filtered_, hand_, fresh_hand_, blob_source_;
};

}  // namespace handtrack
