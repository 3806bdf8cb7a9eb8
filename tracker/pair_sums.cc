#include "tracker/pair_sums.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <numbers>

namespace handtrack {
namespace {

// exp(x) for x <= 0, written so that it vectorises with no slow path: x is clamped to
// -80 (exp(-80) = 1.8e-35 stands for anything smaller: a pair that far apart adds nothing
// measurable), x = n ln2 + r with |r| <= ln2 / 2, exp(r) by its Taylor series to degree
// 12 (truncation below 2e-16 relative), and 2^n put straight into the exponent bits.
// Relative error against std::exp below 1e-15 (tests/objective_test.cc). glibc's vector
// exp would call the scalar exp for lanes that underflow, and GCC moves a clamp written
// as exp(max(x, c)) to after the exp.
[[gnu::always_inline]] inline double ExpNonPositive(double x) {
  x = std::max(x, -80.0);
  const double n = std::floor(x * 1.4426950408889634 + 0.5);  // round(x / ln 2)
  const double r = (x - n * 0.693147180559945286) - n * 2.319046813846299558e-17;
  double p = 1.0 / 479001600;  // 1 / 12!, then Horner down to 1 / 0!
  p = p * r + 1.0 / 39916800, p = p * r + 1.0 / 3628800, p = p * r + 1.0 / 362880;
  p = p * r + 1.0 / 40320, p = p * r + 1.0 / 5040, p = p * r + 1.0 / 720;
  p = p * r + 1.0 / 120, p = p * r + 1.0 / 24, p = p * r + 1.0 / 6;
  p = p * r + 0.5, p = p * r + 1.0, p = p * r + 1.0;
  // n + 1023 lands in the low mantissa bits of n + 1023 + 2^52; shifted up, it is the
  // exponent field of 2^n.
  const uint64_t bits = std::bit_cast<uint64_t>(n + (1023.0 + 4503599627370496.0)) << 52;
  return p * std::bit_cast<double>(bits);
}

}  // namespace

PairSums SumOverRun(const ImageMixture& image, const double* keep, Eigen::Index lo,
                    Eigen::Index hi, const ProjectedGaussian& g, bool with_gradient) {
  const double* __restrict u_i = image.u_px.data();
  const double* __restrict v_i = image.v_px.data();
  const double* __restrict s2_i = image.sigma2_px2.data();
  const double* __restrict d_i = image.depth_mm.data();
  const double* __restrict keep_i = keep;
  const double u = g.u_px, v = g.v_px, d = g.depth_mm;
  const double s = g.sigma_px, s2 = s * s, c = 2 * std::numbers::pi * s2;
  const double inv_window = 1 / g.window_mm, two_over_s = 2 / s;
  double sim = 0, d_u = 0, d_v = 0, d_s = 0, d_d = 0;
  if (!with_gradient) {
    for (Eigen::Index i = lo; i < hi; ++i) {
      const double du = u_i[i] - u, dv = v_i[i] - v, dd = d_i[i] - d;
      const double inv = 1 / (s2_i[i] + s2);
      const double overlap = c * s2_i[i] * inv * ExpNonPositive(-0.5 * (du * du + dv * dv) * inv);
      sim += std::max(0.0, 1 - std::abs(dd) * inv_window) * keep_i[i] * overlap;
    }
    return {sim, 0, 0, 0, 0};
  }
  for (Eigen::Index i = lo; i < hi; ++i) {
    const double du = u_i[i] - u, dv = v_i[i] - v, dd = d_i[i] - d;
    const double inv = 1 / (s2_i[i] + s2);
    const double r2 = du * du + dv * dv;
    const double overlap = c * s2_i[i] * inv * ExpNonPositive(-0.5 * r2 * inv);
    const double delta = std::max(0.0, 1 - std::abs(dd) * inv_window);
    const double w = delta * keep_i[i] * overlap;
    sim += w;
    d_u += w * du * inv;
    d_v += w * dv * inv;
    d_s += w * (two_over_s - 2 * s * inv + r2 * s * inv * inv);
    // d Delta / d depth = sign(d_i - d) / window inside the window, 0 outside.
    const double sign = dd > 0 ? 1.0 : (dd < 0 ? -1.0 : 0.0);
    d_d += delta > 0 ? keep_i[i] * overlap * sign : 0.0;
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

double GaussSumOverRun(const double* __restrict u_i, const double* __restrict v_i,
                       Eigen::Index lo, Eigen::Index hi, double u, double v, double k) {
  double sum = 0;
  for (Eigen::Index i = lo; i < hi; ++i) {
    const double du = u_i[i] - u, dv = v_i[i] - v;
    sum += ExpNonPositive(-(du * du + dv * dv) * k);
  }
  return sum;
}

}  // namespace handtrack
