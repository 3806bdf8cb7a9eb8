#include "tracker/objective.h"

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

double ModelSelfOverlap(const HandModel& model) {
  const std::vector<Eigen::Vector3d> c =
      GaussianCentres(model, ForwardKinematics(model.shape, HandPose::Zero()));
  double sum = 0;
  for (size_t j = 0; j < c.size(); ++j) {
    for (size_t k = 0; k < c.size(); ++k) {
      sum += Overlap3d(c[j] - c[k], model.gaussians[j].sigma_mm, model.gaussians[k].sigma_mm);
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

  // E_sim and E_dan share the loop over (model, image) pairs.
  for (int j = 0; j < n_model; ++j) {
    const Eigen::Vector3d& c = centres[j];
    if (c.z() < kMinDepthMm) continue;
    const double sigma = model.gaussians[j].sigma_mm;
    const double inv_z = 1.0 / c.z();
    const double u = cam.fx * c.x() * inv_z + cam.cx;
    const double v = cam.fy * c.y() * inv_z + cam.cy;
    const double s = sigma * focal * inv_z;
    const double d = c.z() - sigma;
    const double s2 = s * s;
    const double window = 2 * sigma;
    double sim = 0, g_u = 0, g_v = 0, g_s = 0, g_d = 0;           // E_sim pieces
    double nearest_sq = std::numeric_limits<double>::infinity();  // E_dan: nearest data point
    const Eigen::Vector3d* nearest = nullptr;
    for (const ImageGaussian& g : image) {
      const double dist_sq = (g.point_in_camera - c).squaredNorm();
      if (dist_sq < nearest_sq) nearest_sq = dist_sq, nearest = &g.point_in_camera;
      const double du = g.u_px - u, dv = g.v_px - v;
      const double si2 = g.sigma_px * g.sigma_px;
      const double sum = si2 + s2, inv_sum = 1.0 / sum;
      const double r2 = du * du + dv * dv;
      const double overlap =
          2 * std::numbers::pi * si2 * s2 * inv_sum * std::exp(-0.5 * r2 * inv_sum);
      const double o_u = overlap * du * inv_sum;
      const double o_v = overlap * dv * inv_sum;
      const double o_s = overlap * (2 / s - 2 * s * inv_sum + r2 * s * inv_sum * inv_sum);
      const double dd = g.depth_mm - d;
      const double abs_dd = std::abs(dd);
      if (abs_dd < window) {
        const double delta = 1 - abs_dd / window;
        sim += delta * overlap;
        g_u += delta * o_u, g_v += delta * o_v, g_s += delta * o_s;
        g_d += overlap * Sign(dd) / window;
      }
    }
    t.sim += sim * sim_scale;
    // dE/d(u, v, s, d) of this Gaussian, then through the projection to dE/dc.
    const double e_u = w_sim * sim_scale * g_u, e_v = w_sim * sim_scale * g_v;
    const double e_s = w_sim * sim_scale * g_s, e_d = w_sim * sim_scale * g_d;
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
      const double sj = model.gaussians[j].sigma_mm, sk = model.gaussians[k].sigma_mm;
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
