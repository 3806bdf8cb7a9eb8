// Inverse kinematics of a benchmark subject to Dexter 1 labels (5 fingertips and the palm
// centre per frame): Levenberg-Marquardt over the subject's own pose (subject_pose.h), the
// global rotation updated in its tangent space, a forward-difference Jacobian, joint
// limits by projection, and soft priors for what six points leave open (temporal
// smoothness, DIP-PIP coupling, small abduction and opposition).
#pragma once

#include <optional>

#include "datasets/label_text.h"
#include "datasets/synth/subject_hand.h"

namespace handtrack::datasets {

struct LabelIkOptions {
  int first_frame_iterations = 150;
  int iterations = 40;
  double temporal_weight_mm_per_rad = 3.0;    // joints and global rotation towards the last frame
  double temporal_weight_translation = 0.05;  // unitless (mm per mm)
  // DIP flexion ~ 2/3 of PIP flexion (Rijpkema & Girard, SIGGRAPH 1991), fingers only.
  double coupling_weight_mm_per_rad = 15.0;
  double abduction_weight_mm_per_rad = 2.0;  // MCP abduction and thumb opposition towards 0
};

struct LabelIkResult {
  SubjectPose pose;
  std::array<Eigen::Vector3d, kNumLabelPoints> surface_points;  // ground truth, camera frame
  double mean_residual_mm = 0;  // mean distance of the surface points to the valid labels
  int valid_points = 0;
  std::array<bool, kNumSubjectDofs>
      at_limit{};  // joint components the limits hold (SubjectDofs order)
};

// Fits one frame of labels (canonical camera axes, points on the visible surface). With a
// previous pose the fit starts there and is pulled towards it; without one it starts from
// the rest pose rigidly aligned to the labels. With no valid point it returns the
// previous pose (or the rest pose) unchanged.
LabelIkResult FitLabels(const SubjectHand& subject, const LabelFrame& labels,
                        const std::optional<SubjectPose>& previous,
                        const LabelIkOptions& options = {});

}  // namespace handtrack::datasets
