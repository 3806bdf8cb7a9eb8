#include "tracker/hand_tracker.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "tracker/gradient_ascent.h"
#include "tracker/hand_blob.h"
#include "tracker/largest_component.h"
#include "tracker/lbfgs_ascent.h"
#include "tracker/preprocess.h"
#include "tracker/silhouette.h"
#include "tracker/tip_extrema.h"

namespace handtrack {
namespace {

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// Two hands: the part of a frame's mixture in `near` (PartInBox), with its own E_sim
// normaliser, or all of it when none of it lies there. (With the whole's, a hand's E_sim
// weighed about half as much against the priors as alone: on synthtwohands_dev and its
// seed-2 draw, 4 jitter seeds, 19.81 mm against 19.15 with its own.)
ImageMixture NearPartOf(const ImageMixture& whole, const PixelBox& near) {
  ImageMixture part = PartInBox(whole, near, PartNormaliser::kOwn);
  return part.gaussians.empty() ? whole : part;
}

// Two hands: where a hand posed at any of `poses` is fitted, the box of their silhouettes
// grown by kNearPartGrowth.
PixelBox NearBox(const HandModel& model, const std::vector<HandPose>& poses,
                 const CameraIntrinsics& camera) {
  PixelBox box;
  for (const HandPose& theta : poses) box = box.United(ModelSilhouetteBox(model, theta, camera));
  return box.Grown(kNearPartGrowth, camera.width, camera.height);
}

}  // namespace

HandTracker::HandTracker(const CameraIntrinsics& camera, const TrackerConfig& config, HandSide side)
    : camera_(camera), config_(config), detector_(config.recovery) {
  scales_.side = side;
  model_ = MakeHandModel(scales_);
  if (auto e = camera.Check()) throw std::invalid_argument("camera: " + *e);
  if (auto e = config.Check()) throw std::invalid_argument(*e);
  model_self_overlap_ = ModelSelfOverlap(model_, config_.objective.collision_sigma_scale);
}

std::vector<HandPose> HandTracker::InitialPoses(const DepthImage& filtered, int turns,
                                                int shifts) const {
  const HandBlob blob =
      FindHandBlob(filtered, camera_, config_.preprocess.near_mm, config_.preprocess.far_mm);
  // Fingers towards the upper end of the blob (in the image) along its principal axis.
  const int tip_end = blob.axis_ends_in_camera[0].y() < blob.axis_ends_in_camera[1].y() ? 0 : 1;
  const Eigen::Vector3d tip = blob.axis_ends_in_camera[tip_end];
  Eigen::Vector3d axis = tip - blob.axis_ends_in_camera[1 - tip_end];
  axis.z() = 0;  // assume the hand roughly parallel to the image plane
  axis = axis.norm() > 1e-6 ? axis.normalized() : Eigen::Vector3d(0, -1, 0);
  const SkeletonPose rest = ForwardKinematics(model_.shape, HandPose::Zero());
  const double palm_sigma = model_.gaussians.front().sigma_mm;
  std::vector<HandPose> poses;
  // (facing, in-plane turn): the palm towards the camera (+1); with init.palm_away also
  // the back of the hand (-1), after all the palm-towards ones so that the first
  // hypothesis stays the same. The first `turns` of the turns, nearest the axis first.
  constexpr std::array<double, kMaxHypothesisTurns> kTurnsDeg = {0.0, -20.0, 20.0, -40.0, 40.0};
  // Shifts (mm along the axis towards the fingers, and across it along the hand's x), the
  // ones that won re-initialisations most often on the development data first.
  const std::array<Eigen::Vector2d, kMaxHypothesisShifts> kShiftsMm = {
      Eigen::Vector2d(0, 0), Eigen::Vector2d(25, 0), Eigen::Vector2d(0, 15),
      Eigen::Vector2d(-25, 0), Eigen::Vector2d(0, -15)};
  std::vector<std::pair<double, double>> orientations;
  for (const double facing : {1.0, -1.0}) {
    if (facing < 0 && !config_.optimizer.palm_away_hypotheses) break;
    for (int i = 0; i < turns; ++i) orientations.emplace_back(facing, kTurnsDeg[i]);
  }
  for (const auto& [facing, turn_deg] : orientations) {
    const Eigen::Vector3d fingers =
        Eigen::AngleAxisd(turn_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()) * axis;
    // Hand frame: y from the fingers to the wrist, z away from the camera (palm facing it)
    // or, palm away, towards it.
    Eigen::Matrix3d rot;
    rot.col(1) = -fingers;
    rot.col(2) = facing * Eigen::Vector3d::UnitZ();
    rot.col(0) = rot.col(1).cross(rot.col(2));
    const Eigen::Vector3d across = rot.col(0);
    for (int i = 0; i < shifts; ++i) {
      const Eigen::Vector2d& shift_mm = kShiftsMm[i];
      HandPose theta = HandPose::Zero();
      SetGlobalRotation(rot, theta);
      // Middle fingertip near the blob's tip end, the palm's Gaussians just behind the surface.
      theta.head<3>() =
          tip + shift_mm.x() * axis + shift_mm.y() * across - rot * rest.tip_in_camera[kMiddle];
      theta[2] = blob.centroid_in_camera.z() + palm_sigma;
      poses.push_back(theta);
    }
  }
  return poses;
}

FrameOutput HandTracker::Output(const HandPose& theta, FrameDiagnostics diagnostics) const {
  FrameOutput out;
  out.side = scales_.side;
  out.theta = theta;
  out.fingertips_in_camera = ModelFingertips(model_, ForwardKinematics(model_.shape, theta));
  out.diagnostics = diagnostics;
  return out;
}

void CutForearmOf(const HandModel& model, const HandPose& theta, const CameraIntrinsics& camera,
                  double margin_mm, double max_radius_mm, DepthImage& filtered) {
  const Eigen::Isometry3d palm = ForwardKinematics(model.shape, theta).camera_from_bone[kPalmBone];
  CutForearm(filtered, camera, palm.translation(), palm.linear().col(1), margin_mm, max_radius_mm);
}

void HandTracker::CutAtWrist(const DepthImage& filtered, const HandPose& wrist_pose,
                             DepthImage& cut, double cut_radius_mm) const {
  cut = filtered;
  if (config_.preprocess.forearm_cut_mm > 0)
    CutForearmOf(model_, wrist_pose, camera_, config_.preprocess.forearm_cut_mm, cut_radius_mm,
                 cut);
}

HandTracker::Winner HandTracker::BestHypothesis(const ObjectiveContext& ctx,
                                                const std::vector<HandPose>& hypotheses,
                                                int race_iterations, int race_keep) const {
  const int total = config_.optimizer.iterations;
  const bool race = race_iterations > 0 && race_iterations < total &&
                    hypotheses.size() > static_cast<size_t>(race_keep);
  std::vector<AscentResult> runs;
  runs.reserve(hypotheses.size());
  for (const HandPose& start : hypotheses)
    runs.push_back(
        MaximiseObjective(ctx, start, config_.optimizer, race ? race_iterations : total));
  std::vector<size_t> order(runs.size());
  std::iota(order.begin(), order.end(), 0);
  if (race) {
    // Ties keep the hypotheses' order, as without the race.
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return runs[a].terms.total > runs[b].terms.total; });
    order.resize(race_keep);
    std::sort(order.begin(), order.end());
    for (size_t i : order) {
      AscentResult more = MaximiseObjective(ctx, runs[i].theta, config_.optimizer,
                                            total - race_iterations, &runs[i].steps);
      more.iterations += runs[i].iterations;
      more.accepted += runs[i].accepted;
      runs[i] = std::move(more);
    }
  }
  Winner best;
  best.result.terms.total = -std::numeric_limits<double>::infinity();
  for (size_t i : order)
    if (runs[i].terms.total > best.result.terms.total) best = {std::move(runs[i]), i};
  return best;
}

FrameOutput HandTracker::Step(const DepthImage& depth, const OtherHandInFrame* other,
                              const SharedFrame* shared) {
  if (depth.width != camera_.width || depth.height != camera_.height ||
      depth.depth_mm.size() != static_cast<size_t>(depth.width) * depth.height) {
    throw std::invalid_argument(fmt::format("depth frame is {}x{} but the camera is {}x{}",
                                            depth.width, depth.height, camera_.width,
                                            camera_.height));
  }
  FrameDiagnostics diag;
  const auto t0 = std::chrono::steady_clock::now();
  FrameData data = PrepareData(depth, other, other && initialised_ ? shared : nullptr);
  diag.image_gaussians = static_cast<int>(data.image.gaussians.size());
  diag.preprocess_ms = MsSince(t0);

  const auto t1 = std::chrono::steady_clock::now();
  if (data.image.gaussians.empty()) {
    diag.lost = true;
    diag.optimize_ms = MsSince(t1);
    return Output(history_.empty() ? HandPose::Zero() : history_.back(), diag);
  }
  ObjectiveContext ctx = Context(data);
  AscentResult result;
  if (!initialised_) {
    result = Initialise(ctx, data.hypotheses, data);
    diag.silhouette_iou = IoU(result.theta, data);
    // Two hands leave it out (the first frame, split between them, and every other): what
    // this hand does not explain may be the other's.
    if (!data.other && !data.first_frame_masked) FindHeld(result.theta, diag.silhouette_iou, data);
  } else {
    ctx.previous = history_.back();
    ctx.previous2 = history_.size() > 1 ? history_[history_.size() - 2] : history_.back();
    const OptimizerOptions& o = config_.optimizer;
    const HandPose* carried = o.carry_steps && carried_steps_ ? &*carried_steps_ : nullptr;
    result =
        o.lbfgs_memory > 0 && o.max_iterations > o.iterations
            ? LbfgsAscent(ctx, data.predicted, o, o.iterations, o.max_iterations,
                          o.carry_steps ? &carried_pairs_ : nullptr)
            : MaximiseObjective(ctx, data.predicted, o, o.iterations, carried, o.max_iterations);
    diag.silhouette_iou = IoU(result.theta, data);
    if (config_.recovery.enabled) diag.alarms = Alarms(ctx, result, diag.silhouette_iou);
    const bool alarm = diag.alarms != 0;
    if (alarm && !SecondLook(ctx, data, result, diag)) Recover(ctx, data, result, diag);
    if (!alarm) last_good_ = result.theta, tracked_once_ = true;
    // The next frame starts from this frame's steps (or L-BFGS pairs); after a
    // re-initialisation, or on the first frame, from the initial steps (and no pairs).
    carried_steps_.reset();
    if (diag.reinitialised)
      carried_pairs_.clear();
    else
      carried_steps_ = result.steps;
    if (refit_pending_ && KeepForRefit(diag)) RefitWhenDue(ctx, data, result, diag);
    if (diag.reinitialised && !tracked_once_) RefitIfNeverTracked(ctx, data, result, diag);
  }
  diag.terms = result.terms;
  diag.iterations = result.iterations;
  diag.accepted_steps = result.accepted;
  diag.optimize_ms = MsSince(t1);
  Remember(result.theta, diag, data.first_frame_masked);
  return Output(result.theta, diag);
}

HandTracker::FrameData HandTracker::PrepareData(const DepthImage& depth,
                                                const OtherHandInFrame* other,
                                                const SharedFrame* shared) {
  FrameData data;
  data.depth = &depth;
  data.other = other;
  data.shared = shared;
  data.cut_radius_mm = other ? kTwoHandCutRadiusMm : std::numeric_limits<double>::infinity();
  data.first_frame_masked = !initialised_ && first_frame_mask_.size() == depth.depth_mm.size();
  // The forearm is cut at the wrist of the predicted pose, or on the first frame at the
  // wrist of the first start hypothesis (on the blob, below its tip end).
  if (!initialised_) data.hypotheses = StartHypotheses(BlobSource(data));
  data.predicted = initialised_ ? Predict() : data.hypotheses.front();
  // Two hands, once both track: the part of the image, and of the other hand, near this
  // hand's prediction (kNearPartGrowth).
  if (other && initialised_) data.near = NearBox(model_, {data.predicted}, camera_);
  if (data.shared) {
    data.image = NearPartOf(data.shared->image, data.near);
    data.silhouette = data.shared->silhouette;
  }
  if (data.image.gaussians.empty()) {
    CutAtWrist(Filtered(data), data.predicted, hand_, data.cut_radius_mm);
    // The first frame's mixture with its own root cells (quadtree.first_frame_max_leaf_px).
    PreprocessOptions mixture = config_.preprocess;
    if (!initialised_ && mixture.first_frame_max_leaf_px > 0)
      mixture.max_leaf_px = mixture.first_frame_max_leaf_px;
    data.image = BuildImageMixture(hand_, camera_, mixture);
    if (data.image.gaussians.empty()) {
      // A predicted wrist far off the hand can cut all of it away: then the prediction is
      // lost, not the hand. Cut at the wrist of the rest pose on the blob, as recovery does.
      CutAtWrist(Filtered(data), InitialPoses(BlobSource(data), 1, 1).front(), hand_,
                 data.cut_radius_mm);
      data.image = BuildImageMixture(hand_, camera_, mixture);
    }
    data.silhouette = DataSilhouette(hand_);
  }
  if (other && other->silhouette.size() == data.silhouette.size()) {
    // Through pointers and a size held apart from the vectors, so that the loop vectorises.
    uint8_t* own = data.silhouette.data();
    const uint8_t* others = other->silhouette.data();
    const size_t n = data.silhouette.size();
    for (size_t i = 0; i < n; ++i) own[i] &= !others[i];
  }
  return data;
}

ObjectiveContext HandTracker::Context(FrameData& data) const {
  ObjectiveContext ctx{&data.image,         &camera_, &model_, &config_.objective,
                       model_self_overlap_, {},       {}};
  const TermSetting& tip = config_.objective.term("tip");
  if (initialised_ && tip.on && tip.weight > 0) {
    // From the predicted palm, towards its fingers (the hand frame's y points to the wrist).
    const Eigen::Isometry3d palm =
        ForwardKinematics(model_.shape, data.predicted).camera_from_bone[kPalmBone];
    for (const TipExtremum& e :
         GeodesicExtrema(data.image, palm * PalmCentreInHand(model_), -palm.linear().col(1),
                         config_.objective.tip_candidates, config_.objective.tip_min_geodesic_mm))
      data.tip_extrema.push_back(e.point_in_camera);
    ctx.tip_extrema = &data.tip_extrema;
  }
  if (!data.other) {
    if (initialised_ && !held_.empty()) {
      data.near_other =
          held_.Posed(ForwardKinematics(model_.shape, data.predicted).camera_from_bone[kPalmBone]);
      ctx.other_hand = &data.near_other;
    }
    return ctx;
  }
  ctx.other_hand = &data.other->gaussians;
  if (initialised_) {
    data.near_other = OtherHandInBox(data.other->gaussians, camera_, data.near);
    ctx.other_hand = &data.near_other;
    if (config_.hands.occlusion) {
      data.in_view = OcclusionWeights(model_, data.predicted, data.other->gaussians, camera_);
      ctx.visibility = &data.in_view;
    }
  }
  return ctx;
}

const DepthImage& HandTracker::Filtered(FrameData& data) {
  if (data.filtered) return filtered_;
  data.filtered = true;
  if (data.shared) {
    filtered_ = data.shared->filtered;
  } else {
    FilterDepth(*data.depth, config_.preprocess, filtered_);
  }
  if (config_.preprocess.component_step_mm > 0) {
    KeepLargestComponent(filtered_, config_.preprocess.component_step_mm);
  }
  if (data.other && config_.preprocess.forearm_cut_mm > 0) {
    CutForearm(filtered_, camera_, data.other->camera_from_palm.translation(),
               data.other->camera_from_palm.linear().col(1), config_.preprocess.forearm_cut_mm,
               data.cut_radius_mm);
  }
  if (data.first_frame_masked) {
    for (size_t i = 0; i < first_frame_mask_.size(); ++i)
      if (!first_frame_mask_[i]) filtered_.depth_mm[i] = 0.f;
  }
  return filtered_;
}

const DepthImage& HandTracker::BlobSource(FrameData& data) {
  if (data.blob_source) return *data.blob_source;
  data.blob_source = &Filtered(data);
  if (data.other && data.other->silhouette.size() == filtered_.depth_mm.size()) {
    blob_source_ = filtered_;
    for (size_t i = 0; i < data.other->silhouette.size(); ++i)
      if (data.other->silhouette[i]) blob_source_.depth_mm[i] = 0.f;
    data.blob_source = &blob_source_;
  }
  return *data.blob_source;
}

std::vector<HandPose> HandTracker::StartHypotheses(const DepthImage& blob_source) const {
  if (initial_pose_) return {*initial_pose_};
  if (config_.optimizer.wrong_start) {
    HandPose wrong = HandPose::Zero();
    wrong[2] = 400, wrong[5] = std::numbers::pi / 2;
    return {wrong};
  }
  return InitialPoses(blob_source, kMaxHypothesisTurns, kMaxHypothesisShifts);
}

HandPose HandTracker::Predict() const {
  const HandPose& last = history_.back();
  const HandPose before = history_.size() > 1 ? history_[history_.size() - 2] : last;
  return Extrapolate(last, before, config_.optimizer.alpha);
}

double HandTracker::IoU(const HandPose& theta, const FrameData& data) const {
  if (!data.other) return ModelSilhouetteIoU(model_, theta, camera_, data.silhouette);
  const std::vector<uint8_t> model_silhouette = ModelSilhouette(model_, theta, camera_);
  // With two hands, near this hand's model, so that data of the other hand beyond it do
  // not count against this one, and outside the other hand's silhouette: where the two
  // overlap the image shows one of them, and which one is not this IoU's to judge.
  // (Counted there, a hand lost IoU wherever it passed behind or in front of the other,
  // which raised alarms.)
  return SilhouetteIoUNear(model_silhouette, data.silhouette, data.other->silhouette,
                           camera_.width);
}

AscentResult HandTracker::Initialise(ObjectiveContext& ctx, const std::vector<HandPose>& hypotheses,
                                     const FrameData& data) {
  // The hypotheses compete for a few iterations each; the best by E goes on (with
  // init.palm_away, of each side, and the sides compete after more: BestFacing).
  const std::optional<AscentResult> facing = BestFacing(ctx, hypotheses);
  HandPose start = facing ? facing->theta : BestHypothesis(ctx, hypotheses).result.theta;
  if (config_.user_fit.enabled) {
    const auto fit_start = std::chrono::steady_clock::now();
    const AscentResult coarse = facing
                                    ? *facing
                                    : MaximiseObjective(ctx, start, config_.optimizer,
                                                        config_.optimizer.first_frame_iterations);
    const UserFitResult fit = FitUserModel(ctx, {{data.image, data.silhouette, coarse.theta}},
                                           UserScales{.side = scales_.side}, config_);
    SetUserModel(fit.scales, ctx);
    start = fit.thetas.back();
    user_fit_ms_ = MsSince(fit_start);
  }
  AscentResult result =
      MaximiseObjective(ctx, start, config_.optimizer, config_.optimizer.first_frame_iterations);
  initialised_ = true;
  last_good_ = result.theta;
  refit_pending_ = config_.user_fit.enabled && config_.user_fit.frames > 1;
  fit_frames_.clear();
  frames_since_fit_frame_ = 0;
  if (refit_pending_) fit_frames_.push_back({data.image, data.silhouette, result.theta});
  return result;
}

std::optional<AscentResult> HandTracker::BestFacing(const ObjectiveContext& ctx,
                                                    const std::vector<HandPose>& hypotheses) const {
  if (!config_.optimizer.palm_away_hypotheses || hypotheses.size() < 2 || hypotheses.size() % 2)
    return std::nullopt;
  // InitialPoses: the palm-towards hypotheses first, then as many palm-away ones.
  const auto half = static_cast<std::ptrdiff_t>(hypotheses.size() / 2);
  std::optional<AscentResult> best;
  for (const std::vector<HandPose>& side :
       {std::vector<HandPose>(hypotheses.begin(), hypotheses.begin() + half),
        std::vector<HandPose>(hypotheses.begin() + half, hypotheses.end())}) {
    AscentResult r = MaximiseObjective(ctx, BestHypothesis(ctx, side).result.theta,
                                       config_.optimizer, config_.optimizer.first_frame_iterations);
    if (!best || r.terms.total > best->terms.total) best = std::move(r);
  }
  return best;
}

bool HandTracker::SecondLook(const ObjectiveContext& ctx, const FrameData& data,
                             AscentResult& result, FrameDiagnostics& diag) const {
  const int more = config_.recovery.second_look_iterations;
  if (more == 0) return false;
  AscentResult longer =
      MaximiseObjective(ctx, result.theta, config_.optimizer, more, &result.steps);
  const double iou = IoU(longer.theta, data);
  // Still lost: recovery starts from the frame as it was (the longer run can end further
  // off, at a higher E but a lower IoU).
  if (Alarms(ctx, longer, iou)) return false;
  longer.iterations += result.iterations;
  longer.accepted += result.accepted;
  result = std::move(longer);
  diag.silhouette_iou = iou;
  return true;
}

void HandTracker::Recover(const ObjectiveContext& ctx, FrameData& data, AscentResult& result,
                          FrameDiagnostics& diag) {
  // Re-initialise: the rest-pose hypotheses on this frame's blob compete with the tracked
  // pose without the smoothness prior (the motion history is what failed), on a coarse
  // mixture of the frame cut at the blob's wrist (recovery.min_leaf_px).
  diag.recovery_tried = true;
  const std::vector<HandPose> restarts =
      InitialPoses(BlobSource(data), config_.recovery.turns, config_.recovery.shifts);
  CutAtWrist(Filtered(data), restarts.front(), fresh_hand_, data.cut_radius_mm);
  PreprocessOptions coarse_options = config_.preprocess;
  coarse_options.min_leaf_px = config_.recovery.min_leaf_px;
  ImageMixture coarse = BuildImageMixture(fresh_hand_, camera_, coarse_options);
  std::vector<HandPose> candidates = restarts;
  if (config_.recovery.finger_shift_mm > 0) {
    for (const HandPose& shifted : FingerShifted(result.theta)) candidates.push_back(shifted);
  }
  if (config_.recovery.last_good && last_good_) {
    // The last pose that raised no alarm, and its fingers on the blob's rest pose.
    candidates.push_back(*last_good_);
    HandPose fingers_on_blob = restarts.front();
    fingers_on_blob.tail(kNumPoseParams - kNumGlobalParams) =
        last_good_->tail(kNumPoseParams - kNumGlobalParams);
    candidates.push_back(fingers_on_blob);
  }
  candidates.push_back(result.theta);  // last
  ObjectiveContext coarse_ctx = ctx;
  coarse_ctx.previous.reset(), coarse_ctx.previous2.reset();
  coarse_ctx.visibility = nullptr;  // of the predicted pose, not of the candidates
  // Two hands: the part of the frame and of the other hand near the candidates, as near
  // the prediction when tracking (kNearPartGrowth).
  PixelBox near;
  OtherHand near_other;
  if (data.other) {
    near = NearBox(model_, candidates, camera_);
    coarse = NearPartOf(coarse, near);
    near_other = OtherHandInBox(data.other->gaussians, camera_, near);
    coarse_ctx.other_hand = &near_other;
  }
  coarse_ctx.image = &coarse;
  const Winner best = BestHypothesis(coarse_ctx, candidates, config_.recovery.race_iterations,
                                     config_.recovery.race_keep);
  // Taken when it explains the coarse data better than the tracked pose and does not fit
  // the data's silhouette worse. (Without E_dan, as in the ablation, a candidate whose
  // E_sim is below 0 drifts away from the camera, where E_sim rises towards 0 as the
  // model shrinks.)
  if (!(best.result.terms.value[kSimTerm] > EvaluateTerm(coarse_ctx, result.theta, kSimTerm) &&
        IoU(best.result.theta, data) >= diag.silhouette_iou))
    return;
  // Refined on the full mixture: a restart on the blob-cut frame's, the tracked pose on
  // the one it was tracked on.
  ImageMixture fresh;
  ObjectiveContext refine_ctx = coarse_ctx;
  refine_ctx.image = &data.image;
  if (best.index + 1 < candidates.size()) {
    fresh = BuildImageMixture(fresh_hand_, camera_, config_.preprocess);
    if (data.other) fresh = NearPartOf(fresh, near);
    refine_ctx.image = &fresh;
  }
  result = MaximiseObjective(refine_ctx, best.result.theta, config_.optimizer,
                             config_.optimizer.iterations);
  history_.clear();
  diag.reinitialised = true;
  diag.silhouette_iou = IoU(result.theta, data);
}

void HandTracker::RefitWhenDue(ObjectiveContext& ctx, const FrameData& data, AscentResult& result,
                               FrameDiagnostics& diag) {
  fit_frames_.push_back({data.image, data.silhouette, result.theta});
  if (fit_frames_.size() < static_cast<size_t>(config_.user_fit.frames)) return;
  if (!data.other) ctx.other_hand = nullptr;  // the held object is posed for this frame only
  const UserFitResult fit = FitUserModel(ctx, fit_frames_, scales_, config_);
  fit_frames_.clear();
  refit_pending_ = false;
  AdoptFit(fit, ctx, data, result, diag);
}

void HandTracker::RefitIfNeverTracked(ObjectiveContext& ctx, const FrameData& data,
                                      AscentResult& result, FrameDiagnostics& diag) {
  if (!config_.user_fit.enabled || !config_.user_fit.refit_if_never_tracked) return;
  tracked_once_ = true;  // the refit is made once, whatever the frames after it look like
  // As on the first frame: without a held object, then one found at the new fit.
  if (!data.other) ctx.other_hand = nullptr;
  const UserFitResult fit = FitUserModel(ctx, {{data.image, data.silhouette, result.theta}},
                                         UserScales{.side = scales_.side}, config_);
  // The motion history is of the wrong track, as in the re-initialisation.
  ctx.previous.reset(), ctx.previous2.reset();
  AdoptFit(fit, ctx, data, result, diag);
  if (!data.other) FindHeld(result.theta, diag.silhouette_iou, data);
}

void HandTracker::AdoptFit(const UserFitResult& fit, ObjectiveContext& ctx, const FrameData& data,
                           AscentResult& result, FrameDiagnostics& diag) {
  SetUserModel(fit.scales, ctx);
  result =
      MaximiseObjective(ctx, fit.thetas.back(), config_.optimizer, config_.optimizer.iterations);
  diag.silhouette_iou = IoU(result.theta, data);
  diag.user_model_refitted = true;
  carried_steps_.reset();
  carried_pairs_.clear();
  // The detector's medians were of the old model.
  detector_.Clear();
}

void HandTracker::FindHeld(const HandPose& theta, double iou, const FrameData& data) {
  held_ = iou >= config_.held.min_iou
              ? FindHeldObject(model_, theta, data.image, camera_, config_.held)
              : HeldObject{};
}

void HandTracker::Remember(const HandPose& theta, const FrameDiagnostics& diag,
                           bool first_frame_masked) {
  // The first frame of two hands saw only this hand's data: not a frame to compare with.
  if (!diag.reinitialised && !first_frame_masked) {
    detector_.Remember(diag.terms.value[kSimTerm], diag.silhouette_iou);
  }
  history_.push_back(theta);
  if (history_.size() > 2) history_.erase(history_.begin());
}

void HandTracker::SetUserModel(const UserScales& scales, ObjectiveContext& ctx) {
  scales_ = scales;
  model_ = MakeHandModel(scales_);
  model_self_overlap_ = ModelSelfOverlap(model_, config_.objective.collision_sigma_scale);
  ctx.model = &model_;
  ctx.model_self_overlap = model_self_overlap_;
}

bool HandTracker::KeepForRefit(const FrameDiagnostics& diag) {
  if (diag.reinitialised) {
    // Kept at poses of a track that then failed (the first fit may itself have been made
    // at a wrong pose): start again after this frame.
    fit_frames_.clear();
    frames_since_fit_frame_ = 0;
    return false;
  }
  if (diag.recovery_tried) return false;
  if (++frames_since_fit_frame_ < config_.user_fit.frame_spacing) return false;
  frames_since_fit_frame_ = 0;
  return true;
}

std::array<HandPose, 2> HandTracker::FingerShifted(const HandPose& theta) const {
  const Eigen::Vector3d across = GlobalRotation(theta).col(0) * MirrorSign(scales_.side);
  std::array<HandPose, 2> out;
  for (int k = 0; k < 2; ++k) {
    const int dir = k == 0 ? -1 : 1;
    HandPose& c = out[k];
    c = theta;
    c.head<3>() += dir * config_.recovery.finger_shift_mm * across;
    for (int f = kIndex; f <= kLittle; ++f) {
      const int from = f + dir;  // the neighbour whose articulation this finger takes
      if (from < kIndex || from > kLittle) continue;
      for (int j = 0; j < 4; ++j) c[FingerParam(f, j)] = theta[FingerParam(from, j)];
    }
  }
  return out;
}

uint8_t HandTracker::Alarms(const ObjectiveContext& ctx, const AscentResult& result,
                            double iou) const {
  // Of this hand's own fingers only: the hands touching is no sign of a failure. (With
  // E_col switched off, as in an ablation, it is evaluated here: the detector stays.)
  ObjectiveTerms own = result.terms;
  if (config_.recovery.max_col > 0 && !config_.objective.terms[kColTerm].on)
    EvaluateTerm(ctx, result.theta, kColTerm, &own);
  return detector_.Alarms(result.terms.value[kSimTerm], own.col_self, iou);
}

}  // namespace handtrack
