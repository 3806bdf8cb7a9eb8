#include "tracker/pair_sums.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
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

namespace {

// SumOverRun's loop. With kTable, 1 / (s2_i + s2) is looked up, not divided for each
// pair: s2_i is one of the mixture's few sigma^2 (ImageMixture::sigma2_levels). E_sim's
// value and gradient 25.3 -> 23.7 us (BM_TermValueAndGradient/0); the same quotient, but
// -ffast-math had folded the division into the products, so the last bits differ.
template <bool kGradient, bool kTable>
PairSums SumOverRunLoop(const ImageMixture& image, const double* __restrict keep_i, Eigen::Index lo,
                        Eigen::Index hi, const ProjectedGaussian& g) {
  const double* __restrict u_i = image.u_px.data();
  const double* __restrict v_i = image.v_px.data();
  const double* __restrict s2_i = image.sigma2_px2.data();
  const double* __restrict d_i = image.depth_mm.data();
  const double u = g.u_px, v = g.v_px, d = g.depth_mm;
  const double s = g.sigma_px, s2 = s * s, c = 2 * std::numbers::pi * s2;
  const double inv_window = 1 / g.window_mm, two_over_s = 2 / s;
  constexpr int kLevels = ImageMixture::kMaxSigmaLevels;
  double level[kLevels], inv_level[kLevels];
  for (int l = 0; l < kLevels; ++l)
    level[l] = image.sigma2_levels[l], inv_level[l] = 1 / (level[l] + s2);
  double sim = 0, d_u = 0, d_v = 0, d_s = 0, d_d = 0;
  for (Eigen::Index i = lo; i < hi; ++i) {
    const double du = u_i[i] - u, dv = v_i[i] - v, dd = d_i[i] - d;
    double inv;
    if constexpr (kTable) {
      inv = inv_level[0];
      for (int l = 1; l < kLevels; ++l) inv = s2_i[i] == level[l] ? inv_level[l] : inv;
    } else {
      inv = 1 / (s2_i[i] + s2);
    }
    const double r2 = du * du + dv * dv;
    const double overlap = c * s2_i[i] * inv * ExpNonPositive(-0.5 * r2 * inv);
    const double delta = std::max(0.0, 1 - std::abs(dd) * inv_window);
    const double w = delta * keep_i[i] * overlap;
    sim += w;
    if constexpr (kGradient) {
      d_u += w * du * inv;
      d_v += w * dv * inv;
      d_s += w * (two_over_s - 2 * s * inv + r2 * s * inv * inv);
      // d Delta / d depth = sign(d_i - d) / window inside the window, 0 outside.
      const double sign = dd > 0 ? 1.0 : (dd < 0 ? -1.0 : 0.0);
      d_d += delta > 0 ? keep_i[i] * overlap * sign : 0.0;
    }
  }
  return {sim, d_u, d_v, d_s, d_d * inv_window};
}

}  // namespace

PairSums SumOverRun(const ImageMixture& image, const double* keep, Eigen::Index lo, Eigen::Index hi,
                    const ProjectedGaussian& g, bool with_gradient) {
  if (image.sigma2_levels_complete)
    return with_gradient ? SumOverRunLoop<true, true>(image, keep, lo, hi, g)
                         : SumOverRunLoop<false, true>(image, keep, lo, hi, g);
  return with_gradient ? SumOverRunLoop<true, false>(image, keep, lo, hi, g)
                       : SumOverRunLoop<false, false>(image, keep, lo, hi, g);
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

double NearestSqInRunUntil(const ImageMixture& image, const Eigen::Vector3d& c, Eigen::Index lo,
                           Eigen::Index hi, double enough_sq) {
  constexpr Eigen::Index kBlock = 32;  // four of AVX-512's vectors
  double best = kNoDistanceSq;
  for (Eigen::Index b = lo; b < hi && best > enough_sq; b += kBlock)
    best = std::min(best, NearestSqInRun(image, c, b, std::min(b + kBlock, hi)));
  return best;
}

Eigen::Index NearestInRun(const ImageMixture& image, const Eigen::Vector3d& c, Eigen::Index lo,
                          Eigen::Index hi) {
  Eigen::Index best_i = lo;
  double best = kNoDistanceSq;
  for (Eigen::Index i = lo; i < hi; ++i) {
    const double dx = image.x_mm[i] - c.x(), dy = image.y_mm[i] - c.y(),
                 dz = image.depth_mm[i] - c.z();
    const double d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < best) best = d2, best_i = i;
  }
  return best_i;
}

namespace {

// The inner loops, with and without the gradient as separate loops so that each vectorises.
template <bool kGradient>
double ModelPairLoops(const ModelColumns& m, double grad_scale, double* __restrict d_u,
                      double* __restrict d_v, double* __restrict d_s, double* __restrict d_d) {
  const double* __restrict u = m.u_px;
  const double* __restrict v = m.v_px;
  const double* __restrict s = m.sigma_px;
  const double* __restrict d = m.depth_mm;
  const double* __restrict sigma = m.sigma_mm;
  const double* __restrict vis = m.vis;
  constexpr double kTwoPi = 2 * std::numbers::pi;
  double total = 0;
  for (int j = 0; j < m.n; ++j) {
    if (!vis[j]) continue;
    // A pair weighs vis[j] vis[k] (1 but for occlusion weights: objective.h).
    const double gs = grad_scale * vis[j];
    const double uj = u[j], vj = v[j], sj = s[j], sj2 = sj * sj, dj = d[j], sigj = sigma[j];
    double sum = 0, g_u = 0, g_v = 0, g_s = 0, g_d = 0;
    for (int k = j + 1; k < m.n; ++k) {
      const double du = u[k] - uj, dv = v[k] - vj, dd = dj - d[k];
      const double sk = s[k], inv = 1 / (sk * sk + sj2), r2 = du * du + dv * dv;
      const double inv_window = 1 / (sigma[k] + sigj);
      const double overlap = kTwoPi * sj2 * sk * sk * inv * ExpNonPositive(-0.5 * r2 * inv);
      const double delta = std::max(0.0, 1 - std::abs(dd) * inv_window) * vis[k];
      const double w = delta * overlap;
      sum += w;
      if constexpr (kGradient) {
        // dw/du_j = w du inv (du = u_k - u_j), dw/du_k the opposite; the same for v.
        const double wu = gs * w * du * inv, wv = gs * w * dv * inv;
        g_u += wu, d_u[k] -= wu;
        g_v += wv, d_v[k] -= wv;
        g_s += w * (2 / sj - 2 * sj * inv + r2 * sj * inv * inv);
        d_s[k] += gs * w * (2 / sk - 2 * sk * inv + r2 * sk * inv * inv);
        // d Delta / d d_j = -sign(d_j - d_k) / window inside the window, 0 outside.
        const double sign = dd > 0 ? 1.0 : (dd < 0 ? -1.0 : 0.0);
        const double wd = delta > 0 ? -gs * vis[k] * overlap * sign * inv_window : 0.0;
        g_d += wd, d_d[k] -= wd;
      }
    }
    total += vis[j] * sum;
    if constexpr (kGradient) d_u[j] += g_u, d_v[j] += g_v, d_s[j] += gs * g_s, d_d[j] += g_d;
  }
  return total;
}

template <bool kGradient>
double CollisionLoops(int n, const double* __restrict x, const double* __restrict y,
                      const double* __restrict z, const double* __restrict var,
                      const double* __restrict finger, double grad_scale, double* __restrict g_x,
                      double* __restrict g_y, double* __restrict g_z) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  double total = 0;
  for (int j = 0; j < n; ++j) {
    if (finger[j] < 0) continue;
    const double xj = x[j], yj = y[j], zj = z[j], vj = var[j], fj = finger[j];
    double sum = 0, gx = 0, gy = 0, gz = 0;
    for (int k = j + 1; k < n; ++k) {
      const double fk = finger[k];
      const double other = fk >= 0 && fk != fj ? 1.0 : 0.0;
      const double dx = xj - x[k], dy = yj - y[k], dz = zj - z[k];
      const double inv = 1 / (vj + var[k]);
      const double k3 = kTwoPi * vj * var[k] * inv;
      const double overlap =
          other * k3 * std::sqrt(k3) * ExpNonPositive(-0.5 * (dx * dx + dy * dy + dz * dz) * inv);
      sum += overlap;
      if constexpr (kGradient) {
        // d overlap / d c_j = -overlap (c_j - c_k) inv; the opposite for c_k.
        const double f = -grad_scale * overlap * inv;
        gx += f * dx, g_x[k] -= f * dx;
        gy += f * dy, g_y[k] -= f * dy;
        gz += f * dz, g_z[k] -= f * dz;
      }
    }
    total += sum;
    if constexpr (kGradient) g_x[j] += gx, g_y[j] += gy, g_z[j] += gz;
  }
  return total;
}

// The cross loops of two hands: for each of this hand's Gaussians j, the sum over the
// other hand's k, so that the inner loop is a plain reduction. A Gaussian j whose every
// pair lies beyond exp(-kFarExponent) of its peak skips the other hand (the hands are
// apart on most frames): kFarExponent = 40 leaves out less than 4e-18 of a pair's peak.
constexpr double kFarExponent = 40;

// The squared distance from x to [lo, hi].
inline double SqDistanceToRange(double x, double lo, double hi) {
  const double d = std::max({0.0, lo - x, x - hi});
  return d * d;
}

template <bool kGradient>
double CrossPairLoops(const ModelColumns& m, const ModelColumns& o, double grad_scale,
                      double* __restrict d_u, double* __restrict d_v, double* __restrict d_s,
                      double* __restrict d_d) {
  // The other hand's visible centres' box and largest sigma.
  double u_lo = 1e300, u_hi = -1e300, v_lo = 1e300, v_hi = -1e300, s_max = 0;
  for (int k = 0; k < o.n; ++k) {
    if (!o.vis[k]) continue;
    u_lo = std::min(u_lo, o.u_px[k]), u_hi = std::max(u_hi, o.u_px[k]);
    v_lo = std::min(v_lo, o.v_px[k]), v_hi = std::max(v_hi, o.v_px[k]);
    s_max = std::max(s_max, o.sigma_px[k]);
  }
  if (u_hi < u_lo) return 0;
  const double* __restrict u = o.u_px;
  const double* __restrict v = o.v_px;
  const double* __restrict s = o.sigma_px;
  const double* __restrict d = o.depth_mm;
  const double* __restrict sigma = o.sigma_mm;
  const double* __restrict vis = o.vis;
  constexpr double kTwoPi = 2 * std::numbers::pi;
  double total = 0;
  for (int j = 0; j < m.n; ++j) {
    if (!m.vis[j]) continue;
    const double uj = m.u_px[j], vj = m.v_px[j], sj = m.sigma_px[j], sj2 = sj * sj;
    const double dj = m.depth_mm[j], sigj = m.sigma_mm[j];
    // Every pair's exponent is at least 0.5 r^2 / (s_j^2 + s_max^2).
    if (0.5 * (SqDistanceToRange(uj, u_lo, u_hi) + SqDistanceToRange(vj, v_lo, v_hi)) >
        kFarExponent * (sj2 + s_max * s_max))
      continue;
    double sum = 0, g_u = 0, g_v = 0, g_s = 0, g_d = 0;
    for (int k = 0; k < o.n; ++k) {
      const double du = u[k] - uj, dv = v[k] - vj, dd = dj - d[k];
      const double sk = s[k], inv = 1 / (sk * sk + sj2), r2 = du * du + dv * dv;
      const double inv_window = 1 / (sigma[k] + sigj);
      const double overlap = kTwoPi * sj2 * sk * sk * inv * ExpNonPositive(-0.5 * r2 * inv);
      const double delta = std::max(0.0, 1 - std::abs(dd) * inv_window) * vis[k];
      const double w = delta * overlap;
      sum += w;
      if constexpr (kGradient) {
        g_u += w * du * inv, g_v += w * dv * inv;
        g_s += w * (2 / sj - 2 * sj * inv + r2 * sj * inv * inv);
        const double sign = dd > 0 ? 1.0 : (dd < 0 ? -1.0 : 0.0);
        g_d += delta > 0 ? -overlap * sign * inv_window : 0.0;
      }
    }
    // This hand's Gaussian weighs m.vis[j] (1 but for occlusion weights: objective.h).
    total += m.vis[j] * sum;
    if constexpr (kGradient) {
      const double gs = grad_scale * m.vis[j];
      d_u[j] += gs * g_u, d_v[j] += gs * g_v;
      d_s[j] += gs * g_s, d_d[j] += gs * g_d;
    }
  }
  return total;
}

template <bool kGradient>
double CrossCollisionLoops(int n, const double* __restrict x, const double* __restrict y,
                           const double* __restrict z, const double* __restrict var, int n_other,
                           const double* __restrict o_x, const double* __restrict o_y,
                           const double* __restrict o_z, const double* __restrict o_var,
                           double grad_scale, double* __restrict g_x, double* __restrict g_y,
                           double* __restrict g_z) {
  // The other hand's centres' box and largest variance.
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300, z_lo = 1e300, z_hi = -1e300;
  double var_max = 0;
  for (int k = 0; k < n_other; ++k) {
    x_lo = std::min(x_lo, o_x[k]), x_hi = std::max(x_hi, o_x[k]);
    y_lo = std::min(y_lo, o_y[k]), y_hi = std::max(y_hi, o_y[k]);
    z_lo = std::min(z_lo, o_z[k]), z_hi = std::max(z_hi, o_z[k]);
    var_max = std::max(var_max, o_var[k]);
  }
  constexpr double kTwoPi = 2 * std::numbers::pi;
  double total = 0;
  for (int j = 0; j < n; ++j) {
    const double xj = x[j], yj = y[j], zj = z[j], vj = var[j];
    if (0.5 * (SqDistanceToRange(xj, x_lo, x_hi) + SqDistanceToRange(yj, y_lo, y_hi) +
               SqDistanceToRange(zj, z_lo, z_hi)) >
        kFarExponent * (vj + var_max))
      continue;
    double sum = 0, gx = 0, gy = 0, gz = 0;
    for (int k = 0; k < n_other; ++k) {
      const double dx = xj - o_x[k], dy = yj - o_y[k], dz = zj - o_z[k];
      const double inv = 1 / (vj + o_var[k]);
      const double k3 = kTwoPi * vj * o_var[k] * inv;
      const double overlap =
          k3 * std::sqrt(k3) * ExpNonPositive(-0.5 * (dx * dx + dy * dy + dz * dz) * inv);
      sum += overlap;
      if constexpr (kGradient) {
        // d overlap / d c_j = -overlap (c_j - c_k) inv.
        const double f = overlap * inv;
        gx += f * dx, gy += f * dy, gz += f * dz;
      }
    }
    total += sum;
    if constexpr (kGradient)
      g_x[j] -= grad_scale * gx, g_y[j] -= grad_scale * gy, g_z[j] -= grad_scale * gz;
  }
  return total;
}

}  // namespace

double CrossPairOverlaps(const ModelColumns& m, const ModelColumns& o, bool with_gradient,
                         double grad_scale, double* d_u, double* d_v, double* d_s, double* d_d) {
  return with_gradient ? CrossPairLoops<true>(m, o, grad_scale, d_u, d_v, d_s, d_d)
                       : CrossPairLoops<false>(m, o, grad_scale, d_u, d_v, d_s, d_d);
}

double CrossCollisionOverlaps(int n, const double* x, const double* y, const double* z,
                              const double* var, int n_other, const double* o_x, const double* o_y,
                              const double* o_z, const double* o_var, bool with_gradient,
                              double grad_scale, double* g_x, double* g_y, double* g_z) {
  return with_gradient ? CrossCollisionLoops<true>(n, x, y, z, var, n_other, o_x, o_y, o_z, o_var,
                                                   grad_scale, g_x, g_y, g_z)
                       : CrossCollisionLoops<false>(n, x, y, z, var, n_other, o_x, o_y, o_z, o_var,
                                                    grad_scale, g_x, g_y, g_z);
}

double ModelPairOverlaps(const ModelColumns& m, bool with_gradient, double grad_scale, double* d_u,
                         double* d_v, double* d_s, double* d_d) {
  return with_gradient ? ModelPairLoops<true>(m, grad_scale, d_u, d_v, d_s, d_d)
                       : ModelPairLoops<false>(m, grad_scale, d_u, d_v, d_s, d_d);
}

double CollisionOverlaps(int n, const double* x, const double* y, const double* z,
                         const double* var, const double* finger, bool with_gradient,
                         double grad_scale, double* g_x, double* g_y, double* g_z) {
  return with_gradient ? CollisionLoops<true>(n, x, y, z, var, finger, grad_scale, g_x, g_y, g_z)
                       : CollisionLoops<false>(n, x, y, z, var, finger, grad_scale, g_x, g_y, g_z);
}

double GaussSumOverRun(const double* __restrict u_i, const double* __restrict v_i, Eigen::Index lo,
                       Eigen::Index hi, double u, double v, double k) {
  double sum = 0;
  for (Eigen::Index i = lo; i < hi; ++i) {
    const double du = u_i[i] - u, dv = v_i[i] - v;
    sum += ExpNonPositive(-(du * du + dv * dv) * k);
  }
  return sum;
}

}  // namespace handtrack
