// The inner loops of the objective (one projected model Gaussian against a run of the
// depth-sorted image mixture) and of E(C_I, C_I). Compiled with -ffast-math
// (tracker/CMakeLists.txt) so that the sums vectorise; exp is our own, with bounded error
// (pair_sums.cc). Nothing here tests for inf or NaN.
#pragma once

#include <Eigen/Core>

#include "tracker/preprocess.h"

namespace handtrack {

struct ProjectedGaussian {
  double u_px, v_px, sigma_px, depth_mm;
  double window_mm;  // the depth window: Delta = max(0, 1 - |d_i - d| / window)
};

// Sums over image Gaussians i in [lo, hi), each weighted by keep[i], of Delta_i D_i (sim)
// and of its derivatives with respect to the model Gaussian's u, v, sigma_px and depth.
struct PairSums {
  double sim = 0, d_u = 0, d_v = 0, d_s = 0, d_d = 0;
};
PairSums SumOverRun(const ImageMixture& image, const double* keep, Eigen::Index lo, Eigen::Index hi,
                    const ProjectedGaussian& g, bool with_gradient);

// Smallest squared 3D distance from c to an image Gaussian centre in [lo, hi); a huge
// finite number when the run is empty.
double NearestSqInRun(const ImageMixture& image, const Eigen::Vector3d& c, Eigen::Index lo,
                      Eigen::Index hi);

inline constexpr double kNoDistanceSq = 1e300;

// The same, but it may stop early, in blocks, once a distance <= enough_sq is found: then
// it returns the smallest of the part searched (<= enough_sq), else that of the whole run.
double NearestSqInRunUntil(const ImageMixture& image, const Eigen::Vector3d& c, Eigen::Index lo,
                           Eigen::Index hi, double enough_sq);

// The index of the image Gaussian centre nearest to c (3D) in [lo, hi), the first of
// equals (a plain loop: E_dan asks for it only for the few Gaussians that dangle); lo
// when the run is empty.
Eigen::Index NearestInRun(const ImageMixture& image, const Eigen::Vector3d& c, Eigen::Index lo,
                          Eigen::Index hi);

// The projected model Gaussians as columns (n of each).
struct ModelColumns {
  int n;
  const double *u_px, *v_px, *sigma_px, *depth_mm;
  const double* sigma_mm;  // of the 3D Gaussian: the depth window of a pair is the sum
  // Each Gaussian's weight: 0 when not visible, else 1 or its occlusion weight (objective.h's
  // visibility).
  const double* vis;
};

// The pairs of E(C_h, C_h): the sum over visible j < k of vis_j vis_k times the 2D overlap
// of their projections times (1 - |d_j - d_k| / (sigma_j + sigma_k))+. With gradient, adds
// grad_scale x its derivatives with respect to each Gaussian's u, v, sigma_px and depth
// to d_u, d_v, d_s and d_d.
double ModelPairOverlaps(const ModelColumns& m, bool with_gradient, double grad_scale, double* d_u,
                         double* d_v, double* d_s, double* d_d);

// E_col's pairs: the sum over j < k on different fingers (finger >= 0; as doubles) of the
// 3D overlap of Gaussians at (x, y, z) with variances var. With gradient, adds grad_scale
// x its derivatives with respect to each centre to g_x, g_y and g_z.
double CollisionOverlaps(int n, const double* x, const double* y, const double* z,
                         const double* var, const double* finger, bool with_gradient,
                         double grad_scale, double* g_x, double* g_y, double* g_z);

// Two hands: the pairs of this hand's projected Gaussians m with the other hand's o (held
// fixed), each pair once, with the weights, overlap and depth window of ModelPairOverlaps. With
// gradient, adds grad_scale x its derivatives with respect to m's u, v, sigma_px and depth.
double CrossPairOverlaps(const ModelColumns& m, const ModelColumns& o, bool with_gradient,
                         double grad_scale, double* d_u, double* d_v, double* d_s, double* d_d);

// Two hands: E_col's pairs of this hand's Gaussians (x, y, z, var; n of them) with every
// one of the other hand's (o_x, o_y, o_z, o_var; n_other), each pair once, whatever their
// fingers. With gradient, adds grad_scale x its derivatives with respect to this hand's
// centres to g_x, g_y and g_z.
double CrossCollisionOverlaps(int n, const double* x, const double* y, const double* z,
                              const double* var, int n_other, const double* o_x, const double* o_y,
                              const double* o_z, const double* o_var, bool with_gradient,
                              double grad_scale, double* g_x, double* g_y, double* g_z);

// Sum over i in [lo, hi) of exp(-((u_i - u)^2 + (v_i - v)^2) k): the 2D overlaps of one
// Gaussian with a run of Gaussians that all have the same sigma.
double GaussSumOverRun(const double* u_i, const double* v_i, Eigen::Index lo, Eigen::Index hi,
                       double u, double v, double k);

}  // namespace handtrack
