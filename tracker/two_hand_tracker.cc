#include "tracker/two_hand_tracker.h"

#include <chrono>

#include "tracker/preprocess.h"
#include "tracker/silhouette.h"

namespace handtrack {

TwoHandTracker::TwoHandTracker(const CameraIntrinsics& camera, const TrackerConfig& config)
    : camera_(camera),
      config_(config),
      hands_{HandTracker(camera, config, HandSide::kRight),
             HandTracker(camera, config, HandSide::kLeft)} {}

OtherHandInFrame TwoHandTracker::View(size_t hand, const HandPose& theta) const {
  const HandModel& model = hands_[hand].model();
  const SkeletonPose pose = ForwardKinematics(model.shape, theta);
  return {PosedOtherHand(model, pose), pose.camera_from_bone[kPalmBone],
          ModelSilhouette(model, theta, camera_)};
}

namespace {

// The valid pixels of a filtered image in two clusters by 2-means on their 3D points,
// started from the leftmost and the rightmost pixel: masks of the cluster on the image's
// left [0] and on its right [1]. Empty when fewer than two pixels are valid.
std::array<std::vector<uint8_t>, 2> SplitLeftRight(const DepthImage& filtered,
                                                   const CameraIntrinsics& camera) {
  std::vector<size_t> index;
  std::vector<Eigen::Vector3d> points;
  for (size_t i = 0; i < filtered.depth_mm.size(); ++i) {
    if (!(filtered.depth_mm[i] > 0)) continue;
    index.push_back(i);
    points.push_back(camera.Unproject(static_cast<double>(i % filtered.width),
                                      static_cast<double>(i / filtered.width),
                                      filtered.depth_mm[i]));
  }
  std::array<std::vector<uint8_t>, 2> masks;
  if (points.size() < 2) return masks;
  size_t lo = 0, hi = 0;
  for (size_t k = 0; k < index.size(); ++k) {
    if (index[k] % filtered.width < index[lo] % filtered.width) lo = k;
    if (index[k] % filtered.width > index[hi] % filtered.width) hi = k;
  }
  std::array<Eigen::Vector3d, 2> centre = {points[lo], points[hi]};
  std::vector<uint8_t> cluster(points.size(), 0);
  for (int iteration = 0; iteration < 20; ++iteration) {
    std::array<Eigen::Vector3d, 2> sum = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    std::array<double, 2> n = {0, 0};
    for (size_t k = 0; k < points.size(); ++k) {
      cluster[k] = (points[k] - centre[1]).squaredNorm() < (points[k] - centre[0]).squaredNorm();
      sum[cluster[k]] += points[k], ++n[cluster[k]];
    }
    for (int c = 0; c < 2; ++c)
      if (n[c] > 0) centre[c] = sum[c] / n[c];
  }
  masks[0].assign(filtered.depth_mm.size(), 0);
  masks[1].assign(filtered.depth_mm.size(), 0);
  for (size_t k = 0; k < points.size(); ++k) masks[cluster[k]][index[k]] = 1;
  if (centre[1].x() < centre[0].x()) std::swap(masks[0], masks[1]);
  return masks;
}

}  // namespace

void TwoHandTracker::SplitFirstFrame(const DepthImage& depth) {
  std::array<std::vector<uint8_t>, 2> halves =
      SplitLeftRight(FilterDepth(depth, config_.preprocess), camera_);
  if (halves[0].empty()) return;
  hands_[0].SetFirstFrameMask(std::move(halves[0]));  // the right hand: the image's left
  hands_[1].SetFirstFrameMask(std::move(halves[1]));
}

std::array<FrameOutput, 2> TwoHandTracker::Step(const DepthImage& depth) {
  if (!hands_[0].initialised() && !hands_[1].initialised() && depth.width == camera_.width &&
      depth.height == camera_.height &&
      depth.depth_mm.size() == static_cast<size_t>(depth.width) * depth.height)
    SplitFirstFrame(depth);
  // Once both track, the frame is prepared once for both (hand_tracker.h's SharedFrame);
  // its time is split between the hands' preprocessing times.
  const SharedFrame* frame = nullptr;
  double shared_ms = 0;
  if (hands_[0].initialised() && hands_[1].initialised()) {
    const auto start = std::chrono::steady_clock::now();
    Share(depth);
    frame = &shared_;
    shared_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  std::optional<OtherHandInFrame> left_view;
  if (left_pose_) left_view = View(1, *left_pose_);
  std::array<FrameOutput, 2> out;
  out[0] = hands_[0].Step(depth, left_view ? &*left_view : nullptr, frame);
  const OtherHandInFrame right_view = View(0, out[0].theta);
  out[1] = hands_[1].Step(depth, hands_[0].initialised() ? &right_view : nullptr, frame);
  if (hands_[1].initialised()) left_pose_ = out[1].theta;
  for (FrameOutput& hand : out) hand.diagnostics.preprocess_ms += shared_ms / 2;
  return out;
}

void TwoHandTracker::Share(const DepthImage& depth) {
  FilterDepth(depth, config_.preprocess, shared_.filtered);
  DepthImage& cut = shared_cut_;
  cut = shared_.filtered;
  if (config_.preprocess.forearm_cut_mm > 0) {
    for (const HandTracker& hand : hands_)
      CutForearmOf(hand.model(), hand.Predict(), camera_, config_.preprocess.forearm_cut_mm,
                   kTwoHandCutRadiusMm, cut);
  }
  shared_.image = BuildImageMixture(cut, camera_, config_.preprocess);
  shared_.silhouette = DataSilhouette(cut);
}

}  // namespace handtrack
