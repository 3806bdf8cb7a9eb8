// What a term of E (energy_terms.h) is given: the model posed at theta and projected, made
// once per evaluation (objective.cc), and where it adds its derivative.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "tracker/objective.h"

namespace handtrack {

struct TermInput {
  const ObjectiveContext& ctx;
  const HandPose& theta;
  SkeletonPose pose;
  std::vector<Eigen::Vector3d> centres;  // of the model Gaussians, camera frame (mm)
  // Per model Gaussian: its sigma (mm), its projection (ProjectModelGaussian), and its
  // weight w_j (the context's visibility, 1 without; 0 when not visible: then the other
  // columns hold harmless values).
  Eigen::ArrayXd sigma_mm, u_px, v_px, sigma_px, depth_mm, weight;
};

// dE/dtheta is gathered in two parts: per model Gaussian, dE/dc_j (camera frame), which
// objective.cc takes through the kinematic chain once all terms are in, and the terms of
// theta itself (E_lim, E_smo).
struct TermGradient {
  std::vector<Eigen::Vector3d> d_centre;
  HandPose d_theta = HandPose::Zero();
};

// The image Gaussians whose depth lies in (lo_mm, hi_mm): a run of the depth-sorted mixture.
inline std::pair<Eigen::Index, Eigen::Index> DepthRun(const ImageMixture& image, double lo_mm,
                                                      double hi_mm) {
  return {CountDepthBelow<false>(image, lo_mm), CountDepthBelow<true>(image, hi_mm)};
}

}  // namespace handtrack
