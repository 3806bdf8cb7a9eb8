// Tracks single real depth frames (datasets/real_frames.h) and scores what it can without
// a pose label: each frame goes through the tracker's first-frame path (Tracker::Step on a
// fresh Tracker: rest-pose hypotheses on the hand blob, the user-model fit, then
// first_frame_iterations), with the base config plus the sensor's tracker.json.
//
// Scores: the silhouette IoU of the model's projection (silhouette.h ModelSilhouette)
// against the frame's mask.png, when there is one; the same IoU for a control, the
// do-nothing rest pose at the centroid of the hand blob (eval/baseline.h), which shows
// what a pose that merely sits on the hand scores; for an NYU label, the distance of each
// model fingertip to the label's fingertip joint. The tracker never sees the mask or the
// label.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "datasets/real_frames.h"
#include "tracker/tracker.h"

namespace handtrack::eval {

struct NyuTipScore {
  std::array<Eigen::Vector3d, kNumFingers> label_mm;  // thumb..little, camera frame
  std::array<double, kNumFingers> error_mm{};         // 3D distance model tip - label
  std::array<double, kNumFingers> error_px{};         // distance in the image
  // How far each label joint lies behind the measured surface: its d minus the median
  // valid depth of the 3x3 pixels around it (NaN when none is valid).
  std::array<double, kNumFingers> label_behind_surface_mm{};
  double mean_error_mm = 0;
  double mean_error_px = 0;
};

struct RealFrameScore {
  std::string sensor, frame;
  double near_mm = 0, far_mm = 0;  // the range cut used
  bool lost = false;
  int image_gaussians = 0;
  double time_ms = 0;   // the whole Step: preprocessing, hypotheses, user fit, iterations
  double data_iou = 0;  // the tracker's own IoU (model vs its range- and forearm-cut data)
  std::optional<double> mask_iou;
  std::optional<double> control_mask_iou;            // rest pose at the blob centroid
  std::array<Eigen::Vector3d, kNumFingers> tips_mm;  // thumb..little, camera frame
  std::array<Eigen::Vector2d, kNumFingers> tips_px;
  bool tips_in_image = false;  // all five project inside the image
  bool tips_in_range = false;  // all five have a depth inside [near_mm, far_mm]
  // Per fingertip: it lies on measured depth, i.e. some valid pixel within 15 mm of it
  // (across the image plane, at its depth) has a depth within 40 mm of its own.
  std::array<bool, kNumFingers> tip_on_data{};
  int tips_on_data = 0;
  std::optional<NyuTipScore> nyu;
  // Whether the model's palm faces the camera (its palm normal, the hand frame's -z,
  // towards the camera centre), and the frame's facing.txt when it has one: for a hand of
  // the known side, the thumb on the correct side.
  bool model_palm_faces_camera = false;
  std::optional<bool> palm_faces_camera;
  UserScales scales;
  HandPose theta = HandPose::Zero();
};

// The base config with the sensor's tracker.json applied (when it has one).
TrackerConfig SensorConfig(const datasets::RealSensor& sensor, const TrackerConfig& base);

RealFrameScore TrackRealFrame(const datasets::RealSensor& sensor, const datasets::RealFrame& frame,
                              const TrackerConfig& config);

// Every frame of every sensor, in order.
std::vector<RealFrameScore> TrackRealFrames(const std::vector<datasets::RealSensor>& sensors,
                                            const TrackerConfig& base);

// The control pose: the default model's rest pose with its palm centre at the centroid of
// the hand blob (what eval/baseline.h holds).
HandPose RestPoseOnBlob(const DepthImage& depth, const CameraIntrinsics& camera, double near_mm,
                        double far_mm);

}  // namespace handtrack::eval
