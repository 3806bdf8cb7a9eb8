// Depth frame -> mixture of 2D image Gaussians (the paper's Sec. 4.1).
//
// Range cut, median filter, then a quadtree over a min/max/sum pyramid: a node is a leaf
// when the spread between its nearest and furthest valid depth is below c; each leaf with
// valid depth gives one Gaussian with mu = the leaf centre (pixels), sigma = side / sqrt(2),
// unit weight, and depth = mean depth of the leaf's valid pixels.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "tracker/depth_image.h"
#include "tracker/pixel_box.h"
#include "tracker/tracker_config.h"

namespace handtrack {

struct ImageGaussian {
  double u_px, v_px;  // centre, pixels
  double sigma_px;
  double depth_mm;
  Eigen::Vector3d point_in_camera;  // the centre back-projected at depth_mm
};

// Built by MakeImageMixture only, which keeps the columns and the normaliser in step
// with the list.
struct ImageMixture {
  std::vector<ImageGaussian> gaussians;  // in increasing depth
  // The same, one column per quantity, for the objective's vectorised loops.
  Eigen::ArrayXd u_px, v_px, sigma2_px2, depth_mm, x_mm, y_mm;  // z_mm is depth_mm
  // The distinct values of sigma2_px2 (one per quadtree level), when there are at most
  // kMaxSigmaLevels of them (complete; else false and unused): the objective then looks up
  // 1 / (sigma_i^2 + sigma^2) instead of dividing (pair_sums.cc).
  static constexpr int kMaxSigmaLevels = 4;
  std::array<double, kMaxSigmaLevels> sigma2_levels = {-1, -1, -1, -1};
  bool sigma2_levels_complete = false;
  // E(C_I, C_I): the sum of all pairwise 2D overlaps (self included), E_sim's normaliser.
  double self_overlap = 0;
  // An index of the sorted depths for CountDepthBelow: Gaussian i is in bin
  // floor((depth_mm[i] - depth_origin_mm) / kDepthBinMm), and depth_bin_start[b] counts
  // the Gaussians in bins below b (b = 0..bins; the last entry is the count).
  static constexpr double kDepthBinMm = 0.25;
  double depth_origin_mm = 0;
  std::vector<int> depth_bin_start = {0};
};

// The number of Gaussians with depth <= x_mm (kStrict: < x_mm): the same count as a
// binary search over depth_mm, from the index and a step or two along the sorted depths.
// (The objective makes four such searches per model Gaussian and evaluation; as binary
// searches they were a tenth of its time.)
template <bool kStrict>
Eigen::Index CountDepthBelow(const ImageMixture& m, double x_mm) {
  const Eigen::Index bins = static_cast<Eigen::Index>(m.depth_bin_start.size()) - 1;
  const double f = (x_mm - m.depth_origin_mm) * (1 / ImageMixture::kDepthBinMm);
  // Every Gaussian of a lower bin is below x_mm: the bins are monotonic in depth.
  const Eigen::Index b = f >= 0 ? (f < bins ? static_cast<Eigen::Index>(f) : bins) : 0;
  Eigen::Index i = m.depth_bin_start[b];
  const Eigen::Index n = m.depth_mm.size();
  const double* depth = m.depth_mm.data();
  while (i < n && (kStrict ? depth[i] < x_mm : depth[i] <= x_mm)) ++i;
  return i;
}

// Sorts the Gaussians by depth (stable), fills the columns and E(C_I, C_I).
ImageMixture MakeImageMixture(std::vector<ImageGaussian> gaussians);

// The Gaussians of `whole` whose centres lie in `box`, in the same order. kWhole: with the
// normaliser E(C_I, C_I) of the whole, the same E_sim as on the whole but for the pairs
// with the Gaussians left out. kOwn: with the part's own E(C_I, C_I), E_sim as if the part
// were the frame (two hands: each hand's part of the shared frame, so that its E_sim
// weighs against the priors as one hand's does; the whole's, about twice the part's,
// halves it).
enum class PartNormaliser { kWhole, kOwn };
ImageMixture PartInBox(const ImageMixture& whole, const PixelBox& box, PartNormaliser normaliser);

// Range cut and median filter; invalid pixels are 0. The median of a window is taken over
// its valid pixels, and a pixel stays valid only when most of its window is valid.
// Only the bounding box of the pixels in range (plus the window's reach) is filtered.
DepthImage FilterDepth(const DepthImage& depth, const PreprocessOptions& options);
// The same into `out`, whose storage is reused from frame to frame.
void FilterDepth(const DepthImage& depth, const PreprocessOptions& options, DepthImage& out);

// The bounding box of the valid (non-zero) pixels of a filtered image; empty when none is.
PixelBox ValidPixelBox(const DepthImage& filtered);

// Removes the forearm: invalidates pixels whose 3D point lies more than margin_mm past
// the wrist along towards_elbow (unit, camera frame). A model of the hand alone cannot
// explain the forearm, and without the cut the large flat forearm draws the model onto it.
// A finite max_radius_mm cuts only points within that distance of the forearm's axis (the
// line through the wrist along towards_elbow): with two hands, one hand's cut must not
// take the other hand's data.
void CutForearm(DepthImage& filtered, const CameraIntrinsics& camera,
                const Eigen::Vector3d& wrist_in_camera, const Eigen::Vector3d& towards_elbow,
                double margin_mm, double max_radius_mm = std::numeric_limits<double>::infinity());

// Quadtree leaves of a filtered depth image (invalid = 0). Root cells are max_leaf_px
// wide, from the image origin; cells that overhang the image border contain only the
// pixels inside it. Only the root cells that hold valid pixels are visited.
ImageMixture BuildImageMixture(const DepthImage& filtered, const CameraIntrinsics& camera,
                               const PreprocessOptions& options);

// Overlap integral of two unnormalised isotropic 2D Gaussians (peak 1):
// 2 pi s1^2 s2^2 / (s1^2 + s2^2) exp(-r^2 / (2 (s1^2 + s2^2))).
double Overlap2d(double du, double dv, double sigma1, double sigma2);

}  // namespace handtrack
