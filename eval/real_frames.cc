#include "eval/real_frames.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "eval/config_io.h"
#include "tracker/hand_blob.h"
#include "tracker/silhouette.h"

namespace handtrack::eval {

TrackerConfig SensorConfig(const datasets::RealSensor& sensor, const TrackerConfig& base) {
  return sensor.tracker_config ? ReadTrackerConfig(*sensor.tracker_config, base) : base;
}

HandPose RestPoseOnBlob(const DepthImage& depth, const CameraIntrinsics& camera, double near_mm,
                        double far_mm) {
  const HandBlob blob = FindHandBlob(depth, camera, near_mm, far_mm);
  const Eigen::Vector3d palm =
      blob.pixels > 0 ? blob.centroid_in_camera : Eigen::Vector3d(0, 0, 350);
  HandPose theta = HandPose::Zero();
  theta.head<3>() = palm - PalmCentreInHand(MakeHandModel());
  return theta;
}

namespace {

// Median of the valid depths in the 3x3 pixels around (u, v); NaN when none is valid.
double MedianDepthAround(const DepthImage& depth, double u, double v) {
  std::vector<float> values;
  const int cu = static_cast<int>(std::lround(u)), cv = static_cast<int>(std::lround(v));
  for (int y = cv - 1; y <= cv + 1; ++y) {
    for (int x = cu - 1; x <= cu + 1; ++x) {
      if (x < 0 || y < 0 || x >= depth.width || y >= depth.height) continue;
      if (depth.at(x, y) > 0) values.push_back(depth.at(x, y));
    }
  }
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// Some valid pixel within radius_mm of the point (across the image plane) has a depth
// within depth_tolerance_mm of the point's.
bool OnData(const DepthImage& depth, const CameraIntrinsics& camera, const Eigen::Vector3d& p,
            const Eigen::Vector2d& px, double radius_mm, double depth_tolerance_mm) {
  if (p.z() <= 0) return false;
  const int r = static_cast<int>(std::ceil(radius_mm * camera.MeanFocal() / p.z()));
  const int u0 = static_cast<int>(std::lround(px.x())), v0 = static_cast<int>(std::lround(px.y()));
  for (int v = std::max(0, v0 - r); v <= std::min(camera.height - 1, v0 + r); ++v) {
    for (int u = std::max(0, u0 - r); u <= std::min(camera.width - 1, u0 + r); ++u) {
      if ((u - u0) * (u - u0) + (v - v0) * (v - v0) > r * r) continue;
      const float d = depth.at(u, v);
      if (d > 0 && std::abs(d - p.z()) < depth_tolerance_mm) return true;
    }
  }
  return false;
}

}  // namespace

RealFrameScore TrackRealFrame(const datasets::RealSensor& sensor, const datasets::RealFrame& frame,
                              const TrackerConfig& config) {
  const CameraIntrinsics& camera = sensor.camera.camera;
  RealFrameScore score;
  score.sensor = sensor.name;
  score.frame = frame.name;
  score.near_mm = config.preprocess.near_mm;
  score.far_mm = config.preprocess.far_mm;

  Tracker tracker(camera, config);
  const auto start = std::chrono::steady_clock::now();
  const FrameOutput out = tracker.Step(frame.depth);
  score.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  score.lost = out.diagnostics.lost;
  score.image_gaussians = out.diagnostics.image_gaussians;
  score.data_iou = out.diagnostics.silhouette_iou;
  score.scales = tracker.scales();
  score.theta = out.theta;
  const Eigen::Matrix3d camera_from_hand = GlobalRotation(out.theta);
  const Eigen::Vector3d palm_centre =
      out.theta.head<3>() + camera_from_hand * PalmCentreInHand(tracker.model());
  score.model_palm_faces_camera =
      (camera_from_hand * -Eigen::Vector3d::UnitZ()).dot(palm_centre) < 0;
  score.palm_faces_camera = frame.palm_faces_camera;

  score.tips_in_image = score.tips_in_range = true;
  for (int f = 0; f < kNumFingers; ++f) {
    const Eigen::Vector3d& tip = out.fingertips_in_camera[f];
    score.tips_mm[f] = tip;
    const std::optional<Eigen::Vector2d> px = camera.Project(tip);
    score.tips_px[f] = px.value_or(Eigen::Vector2d(-1, -1));
    score.tips_in_image = score.tips_in_image && px && px->x() >= 0 && px->y() >= 0 &&
                          px->x() <= camera.width - 1 && px->y() <= camera.height - 1;
    score.tips_in_range =
        score.tips_in_range && tip.z() >= score.near_mm && tip.z() <= score.far_mm;
    score.tip_on_data[f] = px && OnData(frame.depth, camera, tip, *px, 15, 40);
    score.tips_on_data += score.tip_on_data[f];
  }

  if (!frame.mask.empty()) {
    score.mask_iou = HandMaskIoU(tracker.model(), out.theta, camera, frame.mask);
    const HandPose control = RestPoseOnBlob(frame.depth, camera, score.near_mm, score.far_mm);
    score.control_mask_iou = HandMaskIoU(MakeHandModel(), control, camera, frame.mask);
  }
  if (frame.nyu_joints) {
    const auto joints = datasets::NyuJointsInCamera(*frame.nyu_joints, camera);
    NyuTipScore nyu;
    for (int f = 0; f < kNumFingers; ++f) {
      const int j = datasets::kNyuFingertipJoint[f];
      nyu.label_mm[f] = joints[j];
      nyu.error_mm[f] = (score.tips_mm[f] - joints[j]).norm();
      const Eigen::Vector3d& uvd = frame.nyu_joints->at(j);
      nyu.error_px[f] = (score.tips_px[f] - uvd.head<2>()).norm();
      nyu.label_behind_surface_mm[f] = uvd.z() - MedianDepthAround(frame.depth, uvd.x(), uvd.y());
      nyu.mean_error_mm += nyu.error_mm[f] / kNumFingers;
      nyu.mean_error_px += nyu.error_px[f] / kNumFingers;
    }
    score.nyu = nyu;
  }
  return score;
}

std::vector<RealFrameScore> TrackRealFrames(const std::vector<datasets::RealSensor>& sensors,
                                            const TrackerConfig& base) {
  std::vector<RealFrameScore> scores;
  for (const datasets::RealSensor& sensor : sensors) {
    const TrackerConfig config = SensorConfig(sensor, base);
    for (const datasets::RealFrame& frame : sensor.frames) {
      scores.push_back(TrackRealFrame(sensor, frame, config));
    }
  }
  return scores;
}

}  // namespace handtrack::eval
