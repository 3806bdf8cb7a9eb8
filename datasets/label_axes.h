// The axis convention of label files and its detection. Dexter 1 does not document the
// signs of its labels' x and y in the camera frame (OpenCV's: tracker/depth_image.h), so
// the convention is chosen from the data: the one that puts the most labelled points on
// measured depth.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "datasets/data_error.h"
#include "datasets/label_text.h"
#include "tracker/depth_image.h"

namespace handtrack::datasets {

// Axis convention of label files relative to the canonical camera frame (OpenCV's).
enum class LabelAxes { kAsIs = 0, kNegateX = 1, kNegateY = 2, kNegateXY = 3 };
const char* LabelAxesName(LabelAxes axes);
std::optional<LabelAxes> ParseLabelAxes(const std::string& name);  // "as-is", "neg-x", ...
LabelFrame ApplyLabelAxes(LabelAxes axes, const LabelFrame& frame);
// One point: x and/or y negated. Also how `handtrack score` turns predictions into the
// labels' axes (its --pred-axes).
Eigen::Vector3d ApplyAxes(LabelAxes axes, const Eigen::Vector3d& point);

struct AxisCheck {
  LabelAxes chosen = LabelAxes::kAsIs;
  std::array<double, 4> agree_fraction{};  // per convention, indexed by LabelAxes
  int points_tested = 0;
  bool agrees = false;  // the chosen convention puts at least half the points on depth
  bool overridden = false;
  // No depth to check against (a dataset of labels only): `chosen` is the override, or
  // as-is, and the fractions are empty.
  bool without_depth = false;
};

inline constexpr int kAxisCheckFrames = 30;  // frames ReadSequence's axis check looks at

// Tries the four conventions on the first `max_frames` frames: a labelled point agrees
// when it projects inside the image onto a valid depth pixel (3x3 neighbourhood) whose
// depth is within `tolerance_mm` of its z. Throws DataError on a depth image whose size
// and values disagree.
AxisCheck CheckLabelAxes(const std::vector<DepthImage>& depth,
                         const std::vector<LabelFrame>& labels, const CameraIntrinsics& camera,
                         int max_frames = kAxisCheckFrames, double tolerance_mm = 25.0);

// The same over the label sets of several hands on the same depth (a two-hand sequence):
// one convention for all of them, from all their points.
AxisCheck CheckLabelAxesOfHands(const std::vector<DepthImage>& depth,
                                const std::vector<const std::vector<LabelFrame>*>& hands,
                                const CameraIntrinsics& camera, int max_frames = kAxisCheckFrames,
                                double tolerance_mm = 25.0);

}  // namespace handtrack::datasets
