// E_dan (objective.h): the mean over model Gaussians, each weighed by w_j, of rho(g_j),
// g_j the gap between Gaussian j's 1-sigma sphere and the nearest data point (image
// Gaussian centres back-projected to 3D).
#include <cmath>

#include "tracker/energy_terms.h"
#include "tracker/pair_sums.h"
#include "tracker/term_input.h"

namespace handtrack {
namespace {

using Eigen::Index;

// rho and its derivative: 0 up to near_mm, ((x - near) / (far - near))^2 up to far_mm,
// linear beyond.
double DanglingRamp(double x, double near_mm, double far_mm, double* derivative) {
  const double width = far_mm - near_mm;
  if (x <= near_mm) {
    *derivative = 0;
    return 0;
  }
  const double t = (x - near_mm) / width;
  if (x <= far_mm) {
    *derivative = 2 * t / width;
    return t * t;
  }
  *derivative = 2 / width;
  return 1 + 2 * (t - 1);
}

// The image Gaussian centre nearest to c (3D): its squared distance and the run of the
// depth-sorted mixture that holds it, searched first in [guess_lo, guess_hi). A point at
// distance r from c has |depth - c_z| <= r, so the best distance found there bounds the
// run of depths left to search.
struct NearestData {
  double distance_sq;
  Index lo, hi;
};
NearestData FindNearestData(const ImageMixture& image, const Eigen::Vector3d& c, double guess_sq,
                            Index guess_lo, Index guess_hi) {
  const Index n = image.depth_mm.size();
  if (guess_sq >= kNoDistanceSq) return {NearestSqInRun(image, c, 0, n), 0, n};
  const double r = std::sqrt(guess_sq);
  const auto [lo, hi] = DepthRun(image, c.z() - r - 1e-9, c.z() + r + 1e-9);
  // [lo, hi) holds the guess's nearest, so it meets the guess run: only its ends are new.
  double best = guess_sq;
  if (lo < guess_lo) best = std::min(best, NearestSqInRun(image, c, lo, std::min(guess_lo, hi)));
  if (hi > guess_hi) best = std::min(best, NearestSqInRun(image, c, std::max(guess_hi, lo), hi));
  return {best, std::min(lo, guess_lo), std::max(hi, guess_hi)};
}

}  // namespace

double DanglingTerm(const TermInput& in, double factor, TermGradient* gradient, ObjectiveTerms&) {
  const ObjectiveOptions& opt = *in.ctx.options;
  const ImageMixture& image = *in.ctx.image;
  const int n_model = static_cast<int>(in.centres.size());
  if (image.depth_mm.size() == 0) return 0;
  const double dan_scale = 1.0 / n_model;
  double dan = 0;
  for (int j = 0; j < n_model; ++j) {
    if (!in.weight[j]) continue;
    const Eigen::Vector3d& c = in.centres[j];
    const double sigma = in.sigma_mm[j];
    // The image Gaussians in E_sim's depth window of this one: where the nearest is looked
    // for first, until one is found near enough for rho to be 0: then it is 0 for the
    // nearest too.
    const auto [lo, hi] = DepthRun(image, in.depth_mm[j] - 2 * sigma, in.depth_mm[j] + 2 * sigma);
    const double enough = sigma + opt.dan_near_mm;
    double guess_sq = NearestSqInRunUntil(image, c, lo, hi, enough * enough);
    if (guess_sq < kNoDistanceSq && std::sqrt(guess_sq) - sigma <= opt.dan_near_mm) continue;
    // (Stopped early at a distance that rounds past the ramp's start: the whole run.)
    if (guess_sq <= enough * enough) guess_sq = NearestSqInRun(image, c, lo, hi);
    const NearestData nearest = FindNearestData(image, c, guess_sq, lo, hi);
    const double dist = std::sqrt(nearest.distance_sq);
    double rho_x;
    dan += (dan_scale * in.weight[j]) *
           DanglingRamp(dist - sigma, opt.dan_near_mm, opt.dan_far_mm, &rho_x);
    if (rho_x > 0 && gradient) {
      const Index i = NearestInRun(image, c, nearest.lo, nearest.hi);
      gradient->d_centre[j] +=
          (factor * (dan_scale * in.weight[j]) * rho_x / dist) *
          (c - Eigen::Vector3d(image.x_mm[i], image.y_mm[i], image.depth_mm[i]));
    }
  }
  return dan;
}

}  // namespace handtrack
