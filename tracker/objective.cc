#include "tracker/objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "tracker/pair_sums.h"

namespace handtrack {
namespace {

// rho of E_dan and its derivative.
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

// Each term's weight in E with its switch applied (ObjectiveOptions::use_*: a term
// switched off weighs 0): what both the total and the gradient are weighted by.
struct TermWeights {
  double sim, col, dan, lim, smo;
};

TermWeights SwitchedWeights(const ObjectiveOptions& o) {
  return {o.use_sim ? 1.0 : 0.0, o.use_col ? o.weights.col : 0.0, o.use_dan ? o.weights.dan : 0.0,
          o.use_lim ? o.weights.lim : 0.0, o.use_smo ? o.weights.smo : 0.0};
}

}  // namespace

double WeightedTotal(const ObjectiveTerms& t, const ObjectiveOptions& o) {
  const TermWeights w = SwitchedWeights(o);
  return w.sim * t.sim - w.col * t.col - w.dan * t.dan - w.lim * t.lim - w.smo * t.smo;
}

double Overlap3d(const Eigen::Vector3d& d, double sigma1, double sigma2) {
  const double s1 = sigma1 * sigma1, s2 = sigma2 * sigma2, s = s1 + s2;
  const double k = 2 * std::numbers::pi * s1 * s2 / s;
  return k * std::sqrt(k) * std::exp(-d.squaredNorm() / (2 * s));
}

double ModelSelfOverlap(const HandModel& model, double sigma_scale) {
  const std::vector<Eigen::Vector3d> c =
      GaussianCentres(model, ForwardKinematics(model.shape, HandPose::Zero()));
  double sum = 0;
  for (size_t j = 0; j < c.size(); ++j) {
    for (size_t k = 0; k < c.size(); ++k) {
      sum += Overlap3d(c[j] - c[k], sigma_scale * model.gaussians[j].sigma_mm,
                       sigma_scale * model.gaussians[k].sigma_mm);
    }
  }
  return sum;
}

namespace {

using Eigen::ArrayXd;
using Eigen::Index;

// Image Gaussians whose depth lies in (lo_mm, hi_mm): a run of the depth-sorted mixture.
std::pair<Index, Index> DepthRun(const ImageMixture& image, double lo_mm, double hi_mm) {
  return {CountDepthBelow<false>(image, lo_mm), CountDepthBelow<true>(image, hi_mm)};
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

ObjectiveTerms EvaluateObjective(const ObjectiveContext& ctx, const HandPose& theta,
                                 HandPose* gradient) {
  const ObjectiveOptions& opt = *ctx.options;
  const HandModel& model = *ctx.model;
  const CameraIntrinsics& cam = *ctx.camera;
  const ImageMixture& image = *ctx.image;
  const SkeletonPose pose = ForwardKinematics(model.shape, theta);
  const std::vector<Eigen::Vector3d> centres = GaussianCentres(model, pose);
  const int n_model = static_cast<int>(centres.size());
  const Index n_image = image.depth_mm.size();
  const double focal = cam.MeanFocal();
  const bool want_grad = gradient != nullptr;
  const double sim_scale = image.self_overlap > 0 ? 1.0 / image.self_overlap : 0.0;
  const double dan_scale = 1.0 / n_model;
  const TermWeights weights = SwitchedWeights(opt);
  const double w_sim = weights.sim, w_dan = weights.dan, w_col = weights.col;
  constexpr double kTwoPi = 2 * std::numbers::pi;

  if (ctx.visibility && ctx.visibility->size() != centres.size())
    throw std::invalid_argument("objective: visibility has " +
                                std::to_string(ctx.visibility->size()) + " weights for " +
                                std::to_string(centres.size()) + " model Gaussians");
  ObjectiveTerms t;
  std::vector<Eigen::Vector3d> d_centre(n_model, Eigen::Vector3d::Zero());  // dE/dc_j

  // Projected model Gaussians, as columns. An invisible one has vis = 0 and harmless values.
  ArrayXd pu(n_model), pv(n_model), ps(n_model), pd(n_model), sig(n_model), vis(n_model);
  for (int j = 0; j < n_model; ++j) {
    sig[j] = model.gaussians[j].sigma_mm;
    const ModelProjection p = ProjectModelGaussian(cam, centres[j], sig[j]);
    vis[j] = p.visible ? (ctx.visibility ? (*ctx.visibility)[j] : 1.0) : 0.0;
    pu[j] = p.u_px, pv[j] = p.v_px, ps[j] = p.sigma_px, pd[j] = p.depth_mm;
  }

  // With the clamp, image Gaussian i contributes min(sum_j Delta D_ij, D_ii): it can be
  // explained once, not once per model Gaussian stacked on it. Clamped ones pass no gradient.
  ArrayXd keep = ArrayXd::Ones(n_image);
  if (opt.sim_clamp) {
    ArrayXd explained = ArrayXd::Zero(n_image);
    for (int j = 0; j < n_model; ++j) {
      if (!vis[j]) continue;
      const double window = 2 * sig[j], s2 = ps[j] * ps[j];
      const auto [lo, hi] = DepthRun(image, pd[j] - window, pd[j] + window);
      const Index n = hi - lo;
      if (n <= 0) continue;
      const auto s_i = image.sigma2_px2.segment(lo, n);
      const auto r2 = (image.u_px.segment(lo, n) - pu[j]).square() +
                      (image.v_px.segment(lo, n) - pv[j]).square();
      explained.segment(lo, n) +=
          vis[j] * (1 - (image.depth_mm.segment(lo, n) - pd[j]).abs() / window).max(0.0) *
          (kTwoPi * s2) * s_i / (s_i + s2) * (-0.5 * r2 / (s_i + s2)).exp();
    }
    const ArrayXd self = std::numbers::pi * image.sigma2_px2;
    keep = (explained > self).select(ArrayXd::Zero(n_image), 1.0);
    t.sim += (opt.sim_model_self_term ? 2.0 : 1.0) * explained.min(self).sum() * sim_scale;
  }

  // The model's own projected overlap (with a depth window between model Gaussians),
  // subtracted twice-weighted from E_sim when enabled: E_sim = (2 E(C_I, C_h) - E(C_h, C_h))
  // / E(C_I, C_I), an L2 distance between the mixtures up to a constant.
  // dE/d(u, v, s, d) of each projected model Gaussian from this term:
  ArrayXd self_u = ArrayXd::Zero(n_model), self_v = ArrayXd::Zero(n_model),
          self_s = ArrayXd::Zero(n_model), self_d = ArrayXd::Zero(n_model);
  double cross_factor = 1.0;
  if (opt.sim_model_self_term) {
    cross_factor = 2.0;
    double self = 0;  // the diagonal, pi s_j^2 each; E carries -E(C_h, C_h)
    for (int j = 0; j < n_model; ++j) {
      if (!vis[j]) continue;
      self += vis[j] * vis[j] * (std::numbers::pi * ps[j] * ps[j]);
      self_s[j] -= vis[j] * vis[j] * (sim_scale * kTwoPi * ps[j]);
    }
    const ModelColumns columns{n_model,   pu.data(),  pv.data(), ps.data(),
                               pd.data(), sig.data(), vis.data()};
    // Each pair counted twice.
    self += 2 * ModelPairOverlaps(columns, want_grad, -2 * sim_scale, self_u.data(), self_v.data(),
                                  self_s.data(), self_d.data());
    if (ctx.other_hand) {
      // The pairs of this hand and the other (other_hand.h), each counted twice, with the
      // same 2D overlap and depth window as the pairs above.
      const OtherHand& other = *ctx.other_hand;
      const int n_other = static_cast<int>(other.centre_in_camera.size());
      ArrayXd ou(n_other), ov(n_other), os(n_other), od(n_other), vis_o(n_other);
      for (int k = 0; k < n_other; ++k) {
        const ModelProjection p =
            ProjectModelGaussian(cam, other.centre_in_camera[k], other.sigma_mm[k]);
        vis_o[k] = p.visible;
        ou[k] = p.u_px, ov[k] = p.v_px, os[k] = p.sigma_px, od[k] = p.depth_mm;
      }
      const ModelColumns other_columns{
          n_other, ou.data(), ov.data(), os.data(), od.data(), other.sigma_mm.data(), vis_o.data()};
      self += 2 * CrossPairOverlaps(columns, other_columns, want_grad, -2 * sim_scale,
                                    self_u.data(), self_v.data(), self_s.data(), self_d.data());
    }
    t.sim -= self * sim_scale;
  }

  // E_sim and E_dan: each model Gaussian against the image Gaussians in its depth window
  // (the others contribute nothing), and its nearest data point.
  for (int j = 0; j < n_model; ++j) {
    const Eigen::Vector3d& c = centres[j];
    if (!vis[j]) continue;
    const double sigma = sig[j], inv_z = 1.0 / c.z();
    const double u = pu[j], v = pv[j], s = ps[j], d = pd[j];
    const double window = 2 * sigma;
    const auto [lo, hi] = DepthRun(image, d - window, d + window);
    const PairSums sums = SumOverRun(image, keep.data(), lo, hi, {u, v, s, d, window}, want_grad);
    const double sim = sums.sim, g_u = sums.d_u, g_v = sums.d_v, g_s = sums.d_s, g_d = sums.d_d;
    if (!opt.sim_clamp) t.sim += cross_factor * (vis[j] * sim) * sim_scale;
    // dE/d(u, v, s, d) of this Gaussian, then through the projection to dE/dc.
    const double k = w_sim * sim_scale * cross_factor * vis[j];
    const double e_u = k * g_u + w_sim * self_u[j], e_v = k * g_v + w_sim * self_v[j];
    const double e_s = k * g_s + w_sim * self_s[j], e_d = k * g_d + w_sim * self_d[j];
    Eigen::Vector3d g_dan = Eigen::Vector3d::Zero();
    if (n_image > 0) {
      const double nearest_sq = NearestDataSq(image, c, lo, hi);
      const double dist = std::sqrt(nearest_sq);
      double rho_x;
      t.dan += (dan_scale * vis[j]) *
               DanglingRamp(dist - sigma, opt.dan_near_mm, opt.dan_far_mm, &rho_x);
      if (rho_x > 0 && want_grad) {  // E = ... - w_d E_dan
        const Index i = NearestDataPoint(image, c);
        g_dan = (-w_dan * (dan_scale * vis[j]) * rho_x / dist) *
                (c - Eigen::Vector3d(image.x_mm[i], image.y_mm[i], image.depth_mm[i]));
      }
    }
    if (want_grad) {
      d_centre[j] +=
          Eigen::Vector3d(
              e_u * cam.fx * inv_z, e_v * cam.fy * inv_z,
              -(e_u * cam.fx * c.x() + e_v * cam.fy * c.y() + e_s * sigma * focal) * inv_z * inv_z +
                  e_d) +
          g_dan;
    }
  }

  // E_col: 3D overlap of Gaussians on different fingers.
  const double col_scale = 1.0 / ctx.model_self_overlap;
  ArrayXd cx(n_model), cy(n_model), cz(n_model), finger(n_model);
  for (int j = 0; j < n_model; ++j)
    cx[j] = centres[j].x(), cy[j] = centres[j].y(), cz[j] = centres[j].z(),
    finger[j] = model.gaussians[j].finger;
  const ArrayXd sc2 = (opt.collision_sigma_scale * sig).square();
  ArrayXd col_x = ArrayXd::Zero(n_model), col_y = ArrayXd::Zero(n_model),
          col_z = ArrayXd::Zero(n_model);  // dE/dc from E_col (E carries -w_c)
  t.col = col_scale * CollisionOverlaps(n_model, cx.data(), cy.data(), cz.data(), sc2.data(),
                                        finger.data(), want_grad, -w_col * col_scale, col_x.data(),
                                        col_y.data(), col_z.data());
  t.col_self = t.col;
  if (ctx.other_hand) {
    // Every pair of this hand's and the other hand's Gaussians (other_hand.h).
    const OtherHand& other = *ctx.other_hand;
    const int n_other = static_cast<int>(other.centre_in_camera.size());
    const double kappa2 = opt.collision_sigma_scale * opt.collision_sigma_scale;
    ArrayXd ox(n_other), oy(n_other), oz(n_other), ovar(n_other);
    for (int k = 0; k < n_other; ++k) {
      ox[k] = other.centre_in_camera[k].x(), oy[k] = other.centre_in_camera[k].y();
      oz[k] = other.centre_in_camera[k].z();
      ovar[k] = kappa2 * other.sigma_mm[k] * other.sigma_mm[k];
    }
    t.col += col_scale *
             CrossCollisionOverlaps(n_model, cx.data(), cy.data(), cz.data(), sc2.data(), n_other,
                                    ox.data(), oy.data(), oz.data(), ovar.data(), want_grad,
                                    -w_col * col_scale, col_x.data(), col_y.data(), col_z.data());
  }
  if (want_grad) {
    for (int j = 0; j < n_model; ++j) d_centre[j] += Eigen::Vector3d(col_x[j], col_y[j], col_z[j]);
  }

  if (want_grad) {
    gradient->setZero();
    std::array<int, 10> params;
    for (int j = 0; j < n_model; ++j) {
      const Eigen::Vector3d& g = d_centre[j];
      if (g.isZero(0)) continue;
      const int n = ParamsMovingBone(model.gaussians[j].bone, params);
      for (int i = 0; i < n; ++i) {
        const int p = params[i];
        (*gradient)[p] +=
            p < 3 ? g[p]
                  : pose.axis_in_camera[p].dot((centres[j] - pose.pivot_in_camera[p]).cross(g));
      }
    }
  }

  // E_lim: squared excess over the joint limits.
  const auto& limits = JointLimits();
  for (int p = kNumGlobalParams; p < kNumPoseParams; ++p) {
    const double excess = theta[p] > limits[p].hi_rad   ? theta[p] - limits[p].hi_rad
                          : theta[p] < limits[p].lo_rad ? theta[p] - limits[p].lo_rad
                                                        : 0.0;
    t.lim += excess * excess;
    if (want_grad && opt.use_lim) (*gradient)[p] -= weights.lim * 2 * excess;
  }

  // E_smo: second difference of the pose over three frames, mean over the parameters; of
  // the global rotation, the change of its angular velocity log(R_{t-1}^T R_t).
  if (ctx.previous && ctx.previous2) {
    constexpr double kMean = 1.0 / kNumPoseParams;
    const HandPose velocity = Difference(theta, *ctx.previous);
    HandPose acc = velocity - Difference(*ctx.previous, *ctx.previous2);
    acc.head<3>() *= opt.smo_translation_per_mm;
    t.smo = kMean * acc.squaredNorm();
    if (want_grad && opt.use_smo) {
      HandPose d_acc = 2 * kMean * acc;  // dE_smo / d theta, through acc
      d_acc.head<3>() *= opt.smo_translation_per_mm;
      d_acc.segment<3>(3) = InverseLeftJacobian(velocity.segment<3>(3)) * d_acc.segment<3>(3);
      *gradient -= weights.smo * d_acc;
    }
  }

  t.total = WeightedTotal(t, opt);
  return t;
}

}  // namespace handtrack
