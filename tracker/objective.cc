#include "tracker/objective.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace handtrack {
namespace {

constexpr double kMinDepthMm = 1.0;  // model Gaussians closer than this contribute nothing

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

double Sign(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }

}  // namespace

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

ObjectiveTerms EvaluateObjective(const ObjectiveContext& ctx, const HandPose& theta,
                                 HandPose* gradient) {
  const ObjectiveOptions& opt = *ctx.options;
  const HandModel& model = *ctx.model;
  const CameraIntrinsics& cam = *ctx.camera;
  const std::vector<ImageGaussian>& image = ctx.image->gaussians;
  const SkeletonPose pose = ForwardKinematics(model.shape, theta);
  const std::vector<Eigen::Vector3d> centres = GaussianCentres(model, pose);
  const int n_model = static_cast<int>(centres.size());
  const double focal = cam.MeanFocal();
  const bool want_grad = gradient != nullptr;
  const double sim_scale = ctx.image->self_overlap > 0 ? 1.0 / ctx.image->self_overlap : 0.0;
  const double dan_scale = 1.0 / n_model;
  const double w_sim = opt.use_sim ? 1.0 : 0.0;
  const double w_dan = opt.use_dan ? opt.weights.dan : 0.0;
  const double w_col = opt.use_col ? opt.weights.col : 0.0;

  ObjectiveTerms t;
  std::vector<Eigen::Vector3d> d_centre(n_model, Eigen::Vector3d::Zero());  // dE/dc_j

  // Projected model Gaussians.
  struct Projected {
    bool visible;
    double u, v, s, d;
  };
  std::vector<Projected> proj(n_model);
  for (int j = 0; j < n_model; ++j) {
    const Eigen::Vector3d& c = centres[j];
    const double sigma = model.gaussians[j].sigma_mm;
    proj[j] = {c.z() >= kMinDepthMm, cam.fx * c.x() / c.z() + cam.cx,
               cam.fy * c.y() / c.z() + cam.cy, sigma * focal / c.z(), c.z() - sigma};
  }
  // With the clamp, image Gaussian i contributes min(sum_j Delta D_ij, D_ii): it can be
  // explained once, not once per model Gaussian stacked on it. Clamped ones pass no gradient.
  std::vector<char> clamped(image.size(), 0);
  if (opt.sim_clamp) {
    for (size_t i = 0; i < image.size(); ++i) {
      const ImageGaussian& g = image[i];
      double explained = 0;
      for (int j = 0; j < n_model; ++j) {
        if (!proj[j].visible) continue;
        const double window = 2 * model.gaussians[j].sigma_mm;
        const double abs_dd = std::abs(g.depth_mm - proj[j].d);
        if (abs_dd < window) {
          explained += (1 - abs_dd / window) *
                       Overlap2d(g.u_px - proj[j].u, g.v_px - proj[j].v, g.sigma_px, proj[j].s);
        }
      }
      const double self = std::numbers::pi * g.sigma_px * g.sigma_px;
      clamped[i] = explained > self;
      t.sim += (opt.sim_model_self_term ? 2.0 : 1.0) * std::min(explained, self) * sim_scale;
    }
  }

  // The model's own projected overlap (with a depth window between model Gaussians),
  // subtracted twice-weighted from E_sim when enabled: E_sim = (2 E(C_I, C_h) - E(C_h, C_h))
  // / E(C_I, C_I), an L2 distance between the mixtures up to a constant.
  std::vector<Eigen::Vector4d> d_self(n_model, Eigen::Vector4d::Zero());  // dE/d(u, v, s, d)
  const double self_weight = opt.sim_model_self_term ? 1.0 : 0.0;
  double cross_factor = 1.0;
  if (opt.sim_model_self_term) {
    cross_factor = 2.0;
    double self = 0;
    for (int j = 0; j < n_model; ++j) {
      if (!proj[j].visible) continue;
      const Projected& a = proj[j];
      self += std::numbers::pi * a.s * a.s;
      d_self[j][2] -= self_weight * sim_scale * 2 * std::numbers::pi * a.s;
      for (int k = j + 1; k < n_model; ++k) {
        if (!proj[k].visible) continue;
        const Projected& b = proj[k];
        const double window = model.gaussians[j].sigma_mm + model.gaussians[k].sigma_mm;
        const double dd = a.d - b.d, abs_dd = std::abs(dd);
        if (abs_dd >= window) continue;
        const double delta = 1 - abs_dd / window;
        const double du = b.u - a.u, dv = b.v - a.v, r2 = du * du + dv * dv;
        const double sum = a.s * a.s + b.s * b.s, inv_sum = 1.0 / sum;
        const double overlap =
            2 * std::numbers::pi * a.s * a.s * b.s * b.s * inv_sum * std::exp(-0.5 * r2 * inv_sum);
        self += 2 * delta * overlap;                     // ordered pairs (j, k) and (k, j)
        const double k2 = -2 * self_weight * sim_scale;  // E carries -E(C_h, C_h)
        const Eigen::Vector4d gj(
            delta * overlap * du * inv_sum, delta * overlap * dv * inv_sum,
            delta * overlap * (2 / a.s - 2 * a.s * inv_sum + r2 * a.s * inv_sum * inv_sum),
            -overlap * Sign(dd) / window);
        const Eigen::Vector4d gk(
            -gj[0], -gj[1],
            delta * overlap * (2 / b.s - 2 * b.s * inv_sum + r2 * b.s * inv_sum * inv_sum), -gj[3]);
        d_self[j] += k2 * gj;
        d_self[k] += k2 * gk;
      }
    }
    t.sim -= self * sim_scale;
  }

  // E_sim and E_dan share the loop over (model, image) pairs.
  for (int j = 0; j < n_model; ++j) {
    const Eigen::Vector3d& c = centres[j];
    if (!proj[j].visible) continue;
    const double sigma = model.gaussians[j].sigma_mm;
    const double inv_z = 1.0 / c.z();
    const double u = proj[j].u, v = proj[j].v, s = proj[j].s, d = proj[j].d;
    const double s2 = s * s;
    const double window = 2 * sigma;
    double sim = 0, g_u = 0, g_v = 0, g_s = 0, g_d = 0;           // E_sim pieces
    double nearest_sq = std::numeric_limits<double>::infinity();  // E_dan: nearest data point
    const Eigen::Vector3d* nearest = nullptr;
    for (size_t i = 0; i < image.size(); ++i) {
      const ImageGaussian& g = image[i];
      const double dist_sq = (g.point_in_camera - c).squaredNorm();
      if (dist_sq < nearest_sq) nearest_sq = dist_sq, nearest = &g.point_in_camera;
      if (clamped[i]) continue;
      const double dd = g.depth_mm - d;
      const double abs_dd = std::abs(dd);
      if (abs_dd >= window) continue;
      const double du = g.u_px - u, dv = g.v_px - v;
      const double si2 = g.sigma_px * g.sigma_px;
      const double sum = si2 + s2, inv_sum = 1.0 / sum;
      const double r2 = du * du + dv * dv;
      const double overlap =
          2 * std::numbers::pi * si2 * s2 * inv_sum * std::exp(-0.5 * r2 * inv_sum);
      const double delta = 1 - abs_dd / window;
      sim += delta * overlap;
      g_u += delta * overlap * du * inv_sum;
      g_v += delta * overlap * dv * inv_sum;
      g_s += delta * overlap * (2 / s - 2 * s * inv_sum + r2 * s * inv_sum * inv_sum);
      g_d += overlap * Sign(dd) / window;
    }
    if (!opt.sim_clamp) t.sim += cross_factor * sim * sim_scale;
    // dE/d(u, v, s, d) of this Gaussian, then through the projection to dE/dc.
    const double k = w_sim * sim_scale * cross_factor;
    const double e_u = k * g_u + w_sim * d_self[j][0], e_v = k * g_v + w_sim * d_self[j][1];
    const double e_s = k * g_s + w_sim * d_self[j][2], e_d = k * g_d + w_sim * d_self[j][3];
    Eigen::Vector3d g_dan = Eigen::Vector3d::Zero();
    if (nearest) {
      const double dist = std::sqrt(nearest_sq);
      double rho_x;
      t.dan += dan_scale * DanglingRamp(dist - sigma, opt.dan_near_mm, opt.dan_far_mm, &rho_x);
      if (rho_x > 0)
        g_dan = (-w_dan * dan_scale * rho_x / dist) * (c - *nearest);  // E = ... - w_d E_dan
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
  for (int j = 0; j < n_model; ++j) {
    const int fj = model.gaussians[j].finger;
    if (fj < 0) continue;
    for (int k = j + 1; k < n_model; ++k) {
      const int fk = model.gaussians[k].finger;
      if (fk < 0 || fk == fj) continue;
      const double sj = opt.collision_sigma_scale * model.gaussians[j].sigma_mm;
      const double sk = opt.collision_sigma_scale * model.gaussians[k].sigma_mm;
      const Eigen::Vector3d diff = centres[j] - centres[k];
      const double overlap = Overlap3d(diff, sj, sk);
      t.col += overlap * col_scale;
      if (want_grad) {
        // d overlap / d c_j = -overlap (c_j - c_k) / (sj^2 + sk^2); E carries -w_c.
        const Eigen::Vector3d g = (w_col * col_scale * overlap / (sj * sj + sk * sk)) * diff;
        d_centre[j] += g;
        d_centre[k] -= g;
      }
    }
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
    if (want_grad && opt.use_lim) (*gradient)[p] -= opt.weights.lim * 2 * excess;
  }

  // E_smo: second difference of the pose over three frames, mean over the parameters.
  if (ctx.previous && ctx.previous2) {
    constexpr double kMean = 1.0 / kNumPoseParams;
    for (int p = 0; p < kNumPoseParams; ++p) {
      const double scale = p < 3 ? opt.smo_translation_per_mm : 1.0;
      const double acc = scale * (theta[p] - 2 * (*ctx.previous)[p] + (*ctx.previous2)[p]);
      t.smo += kMean * acc * acc;
      if (want_grad && opt.use_smo) (*gradient)[p] -= opt.weights.smo * kMean * 2 * acc * scale;
    }
  }

  t.total = w_sim * t.sim - w_col * t.col - w_dan * t.dan -
            (opt.use_lim ? opt.weights.lim : 0.0) * t.lim -
            (opt.use_smo ? opt.weights.smo : 0.0) * t.smo;
  return t;
}

}  // namespace handtrack
