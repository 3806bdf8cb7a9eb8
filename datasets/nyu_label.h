// The NYU Hand Pose Dataset's 14-joint label (Tompson et al., ACM TOG 2014): one line of
// 14 x (u, v, d), pixel column and row of the 640x480 depth image and depth in mm, as the
// common 14-joint evaluation subset of NYU's 36 joints (indices 0, 3, 6, ..., 30, 31, 32)
// is usually exported.
//
// Joint order: little tip, little middle joint, ring tip, ring middle, middle tip, middle
// middle, index tip, index middle, thumb tip, thumb middle, thumb base, wrist (two), palm
// centre. NYU names its fingers F1 (little) .. F4 (index); the order was also checked on
// the vendored frame: the tips are the top ends of the finger chains, the middle finger's
// is the highest, the little finger's the lowest, and the thumb lies on the index side.
//
// The "tip" joints are joints of NYU's fitted hand model, not points on the skin: their
// depth lies a few mm behind the measured surface (3-11 mm for the five tips of the
// vendored frame), nearer the end of the last phalanx's axis than its outer surface.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>

#include "tracker/depth_image.h"

namespace handtrack::datasets {

inline constexpr int kNyuJoints = 14;
// Index of each fingertip joint, thumb..little (the project's finger order).
inline constexpr std::array<int, 5> kNyuFingertipJoint = {8, 6, 4, 2, 0};

using NyuJointsUvd = std::array<Eigen::Vector3d, kNyuJoints>;

// Reads 42 whitespace-separated numbers (u, v, d per joint). Throws DataError naming the
// file on a missing file, a count other than 42, an unparsable or non-finite number, or
// d <= 0.
NyuJointsUvd ReadNyuJointsUvd(const std::filesystem::path& file);

// The joints in the camera frame (mm): each (u, v, d) unprojected with `camera`.
std::array<Eigen::Vector3d, kNyuJoints> NyuJointsInCamera(const NyuJointsUvd& uvd,
                                                          const CameraIntrinsics& camera);

}  // namespace handtrack::datasets
