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

// Squared distance from c to the nearest image Gaussian centre (3D), searched first in
// [guess_lo, guess_hi): a point at distance r from c has |depth - c_z| <= r, so the best
// distance found there bounds the run of depths left to search.
double NearestDataSq(const ImageMixture& image, const Eigen::Vector3d& c, Index guess_lo,
                     Index guess_hi) {
  const double guess_sq = NearestSqInRun(image, c, guess_lo, guess_hi);
  if (guess_sq >= kNoDistanceSq) return NearestSqInRun(image, c, 0, image.depth_mm.size());
  const double r = std::sqrt(guess_sq);
  const auto [lo, hi] = DepthRun(image, c.z() - r - 1e-9, c.z() + r + 1e-9);
  return NearestSqInRun(image, c, lo, hi);
}

// The index of the image Gaussian centre nearest to c (3D); the mixture is not empty.
Index NearestDataPoint(const ImageMixture& image, const Eigen::Vector3d& c) {
  Index best;
  ((image.x_mm - c.x()).square() + (image.y_mm - c.y()).square() +
   (image.depth_mm - c.z()).square())
      .minCoeff(&best);
  return best;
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
    // for first.
    const auto [lo, hi] = DepthRun(image, in.depth_mm[j] - 2 * sigma, in.depth_mm[j] + 2 * sigma);
    const double dist = std::sqrt(NearestDataSq(image, c, lo, hi));
    double rho_x;
    dan += (dan_scale * in.weight[j]) *
           DanglingRamp(dist - sigma, opt.dan_near_mm, opt.dan_far_mm, &rho_x);
    if (rho_x > 0 && gradient) {
      const Index i = NearestDataPoint(image, c);
      gradient->d_centre[j] +=
          (factor * (dan_scale * in.weight[j]) * rho_x / dist) *
          (c - Eigen::Vector3d(image.x_mm[i], image.y_mm[i], image.depth_mm[i]));
    }
  }
  return dan;
}

}  // namespace handtrack
