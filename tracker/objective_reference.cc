// Plain reference implementation of the objective: each term on its own, straight from
// its definition in objective.h. Slow and simple on purpose.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include "tracker/objective.h"

namespace handtrack {
namespace {

struct Projection {
  bool visible;
  double u, v, sigma_px, depth_mm;
};

Projection Project(const CameraIntrinsics& cam, const Eigen::Vector3d& c, double sigma) {
  if (c.z() < 1.0) return {false, 0, 0, 0, 0};
  return {true, cam.fx * c.x() / c.z() + cam.cx, cam.fy * c.y() / c.z() + cam.cy,
          sigma * cam.MeanFocal() / c.z(), c.z() - sigma};
}

// Model Gaussian j's weight w_j (objective.h's visibility; 1 without).
double Weight(const ObjectiveContext& ctx, size_t j) {
  return ctx.visibility ? (*ctx.visibility)[j] : 1.0;
}

double Similarity(const ObjectiveContext& ctx, const std::vector<Eigen::Vector3d>& centres) {
  double sum = 0;
  for (const ImageGaussian& i : ctx.image->gaussians) {
    double explained = 0;
    for (size_t j = 0; j < centres.size(); ++j) {
      const double sigma = ctx.model->gaussians[j].sigma_mm;
      const Projection p = Project(*ctx.camera, centres[j], sigma);
      if (!p.visible) continue;
      const double delta = std::max(0.0, 1 - std::abs(i.depth_mm - p.depth_mm) / (2 * sigma));
      explained +=
          Weight(ctx, j) * delta * Overlap2d(i.u_px - p.u, i.v_px - p.v, i.sigma_px, p.sigma_px);
    }
    sum += ctx.options->sim_clamp ? std::min(explained, std::numbers::pi * i.sigma_px * i.sigma_px)
                                  : explained;
  }
  if (ctx.options->sim_model_self_term) {
    double self = 0;
    for (size_t j = 0; j < centres.size(); ++j) {
      for (size_t k = 0; k < centres.size(); ++k) {
        const double sj = ctx.model->gaussians[j].sigma_mm, sk = ctx.model->gaussians[k].sigma_mm;
        const Projection a = Project(*ctx.camera, centres[j], sj),
                         b = Project(*ctx.camera, centres[k], sk);
        if (!a.visible || !b.visible) continue;
        const double delta = std::max(0.0, 1 - std::abs(a.depth_mm - b.depth_mm) / (sj + sk));
        self += Weight(ctx, j) * Weight(ctx, k) * delta *
                Overlap2d(a.u - b.u, a.v - b.v, a.sigma_px, b.sigma_px);
      }
    }
    if (ctx.other_hand) {  // E(C_h, C_o) twice (other_hand.h)
      const OtherHand& o = *ctx.other_hand;
      for (size_t j = 0; j < centres.size(); ++j) {
        for (size_t k = 0; k < o.centre_in_camera.size(); ++k) {
          const double sj = ctx.model->gaussians[j].sigma_mm, sk = o.sigma_mm[k];
          const Projection a = Project(*ctx.camera, centres[j], sj),
                           b = Project(*ctx.camera, o.centre_in_camera[k], sk);
          if (!a.visible || !b.visible) continue;
          const double delta = std::max(0.0, 1 - std::abs(a.depth_mm - b.depth_mm) / (sj + sk));
          self +=
              2 * Weight(ctx, j) * delta * Overlap2d(a.u - b.u, a.v - b.v, a.sigma_px, b.sigma_px);
        }
      }
    }
    sum = 2 * sum - self;
  }
  return ctx.image->self_overlap > 0 ? sum / ctx.image->self_overlap : 0;
}

double Collision(const ObjectiveContext& ctx, const std::vector<Eigen::Vector3d>& centres) {
  double sum = 0;
  const auto& g = ctx.model->gaussians;
  for (size_t j = 0; j < centres.size(); ++j) {
    for (size_t k = j + 1; k < centres.size(); ++k) {
      if (g[j].finger < 0 || g[k].finger < 0 || g[j].finger == g[k].finger) continue;
      const double kappa = ctx.options->collision_sigma_scale;
      sum += Overlap3d(centres[j] - centres[k], kappa * g[j].sigma_mm, kappa * g[k].sigma_mm);
    }
  }
  if (ctx.other_hand) {  // every pair of the two hands (other_hand.h)
    const OtherHand& o = *ctx.other_hand;
    const double kappa = ctx.options->collision_sigma_scale;
    for (size_t j = 0; j < centres.size(); ++j) {
      for (size_t k = 0; k < o.centre_in_camera.size(); ++k)
        sum += Overlap3d(centres[j] - o.centre_in_camera[k], kappa * g[j].sigma_mm,
                         kappa * o.sigma_mm[k]);
    }
  }
  return sum / ctx.model_self_overlap;
}

double Dangling(const ObjectiveContext& ctx, const std::vector<Eigen::Vector3d>& centres) {
  const ObjectiveOptions& o = *ctx.options;
  double sum = 0;
  for (size_t j = 0; j < centres.size(); ++j) {
    if (centres[j].z() < 1.0 || ctx.image->gaussians.empty()) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (const ImageGaussian& i : ctx.image->gaussians)
      nearest = std::min(nearest, (i.point_in_camera - centres[j]).norm());
    const double gap = nearest - ctx.model->gaussians[j].sigma_mm;
    const double t = (gap - o.dan_near_mm) / (o.dan_far_mm - o.dan_near_mm);
    sum +=
        Weight(ctx, j) * (gap <= o.dan_near_mm ? 0.0 : (gap <= o.dan_far_mm ? t * t : 2 * t - 1));
  }
  return sum / static_cast<double>(centres.size());
}

double Limits(const HandPose& theta) {
  double sum = 0;
  for (int p = kNumGlobalParams; p < kNumPoseParams; ++p) {
    const JointLimit l = JointLimits()[p];
    sum += std::pow(std::max(0.0, theta[p] - l.hi_rad), 2) +
           std::pow(std::max(0.0, l.lo_rad - theta[p]), 2);
  }
  return sum;
}

double Smoothness(const ObjectiveContext& ctx, const HandPose& theta) {
  if (!ctx.previous || !ctx.previous2) return 0;
  HandPose acc = Difference(theta, *ctx.previous) - Difference(*ctx.previous, *ctx.previous2);
  acc.head<3>() *= ctx.options->smo_translation_per_mm;
  return acc.squaredNorm() / kNumPoseParams;
}

}  // namespace

ObjectiveTerms EvaluateObjectiveReference(const ObjectiveContext& ctx, const HandPose& theta) {
  const std::vector<Eigen::Vector3d> centres =
      GaussianCentres(*ctx.model, ForwardKinematics(ctx.model->shape, theta));
  const ObjectiveOptions& o = *ctx.options;
  ObjectiveTerms t;
  // By kEnergyTerms' keys; a term switched off is 0, as in EvaluateObjective.
  auto set = [&](std::string_view key, double value) {
    const size_t i = TermIndex(key);
    t.value.at(i) = o.terms[i].on ? value : 0.0;
  };
  set("sim", Similarity(ctx, centres));
  set("col", Collision(ctx, centres));
  set("dan", Dangling(ctx, centres));
  set("lim", Limits(theta));
  set("smo", Smoothness(ctx, theta));
  ObjectiveContext own = ctx;  // E_col without the other hand
  own.other_hand = nullptr;
  t.col_self = o.terms[kColTerm].on ? Collision(own, centres) : 0.0;
  t.total = WeightedTotal(t, o);
  return t;
}

}  // namespace handtrack
