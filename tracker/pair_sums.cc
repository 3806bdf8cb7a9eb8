#include "tracker/pair_sums.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace handtrack {

PairSums SumOverRun(const ImageMixture& image, const double* keep, Eigen::Index lo,
                    Eigen::Index hi, const ProjectedGaussian& g, bool with_gradient) {
  const double* __restrict u_i = image.u_px.data();
  const double* __restrict v_i = image.v_px.data();
  const double* __restrict s2_i = image.sigma2_px2.data();
  const double* __restrict d_i = image.depth_mm.data();
  const double s = g.sigma_px, s2 = s * s, c = 2 * std::numbers::pi * s2;
  const double inv_window = 1 / g.window_mm, two_over_s = 2 / s;
  double sim = 0, d_u = 0, d_v = 0, d_s = 0, d_d = 0;
  if (!with_gradient) {
    for (Eigen::Index i = lo; i < hi; ++i) {
      const double du = u_i[i] - g.u_px, dv = v_i[i] - g.v_px, dd = d_i[i] - g.depth_mm;
      const double inv = 1 / (s2_i[i] + s2);
      const double overlap = c * s2_i[i] * inv * std::exp(-0.5 * (du * du + dv * dv) * inv);
      sim += std::max(0.0, 1 - std::abs(dd) * inv_window) * keep[i] * overlap;
    }
    return {sim, 0, 0, 0, 0};
  }
  for (Eigen::Index i = lo; i < hi; ++i) {
    const double du = u_i[i] - g.u_px, dv = v_i[i] - g.v_px, dd = d_i[i] - g.depth_mm;
    const double inv = 1 / (s2_i[i] + s2);
    const double r2 = du * du + dv * dv;
    const double overlap = c * s2_i[i] * inv * std::exp(-0.5 * r2 * inv);
    const double delta = std::max(0.0, 1 - std::abs(dd) * inv_window);
    const double w = delta * keep[i] * overlap;
    sim += w;
    d_u += w * du * inv;
    d_v += w * dv * inv;
    d_s += w * (two_over_s - 2 * s * inv + r2 * s * inv * inv);
    // d Delta / d depth = sign(d_i - d) / window inside the window, 0 outside.
    const double sign = dd > 0 ? 1.0 : (dd < 0 ? -1.0 : 0.0);
    d_d += delta > 0 ? keep[i] * overlap * sign : 0.0;
  }
  return {sim, d_u, d_v, d_s, d_d * inv_window};
}

double NearestSqInRun(const ImageMixture& image, const Eigen::Vector3d& c, Eigen::Index lo,
                      Eigen::Index hi) {
  const double* __restrict x = image.x_mm.data();
  const double* __restrict y = image.y_mm.data();
  const double* __restrict z = image.depth_mm.data();
  double best = kNoDistanceSq;
  for (Eigen::Index i = lo; i < hi; ++i) {
    const double dx = x[i] - c.x(), dy = y[i] - c.y(), dz = z[i] - c.z();
    best = std::min(best, dx * dx + dy * dy + dz * dz);
  }
  return best;
}

}  // namespace handtrack
