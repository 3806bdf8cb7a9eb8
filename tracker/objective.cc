#include "tracker/objective.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "tracker/term_input.h"

namespace handtrack {

namespace {

// A term's signed weight in E: E_sim is added, the penalties subtracted.
double Factor(size_t term, const ObjectiveOptions& o) {
  return term == kSimTerm ? 1.0 : -o.terms[term].weight;
}

}  // namespace

double WeightedTotal(const ObjectiveTerms& t, const ObjectiveOptions& o) {
  double total = 0;
  for (size_t i = 0; i < kNumEnergyTerms; ++i)
    if (o.terms[i].on) total += Factor(i, o) * t.value[i];
  return total;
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

// The model posed at theta and projected: what every term is given.
TermInput PoseModel(const ObjectiveContext& ctx, const HandPose& theta) {
  TermInput in{ctx, theta, ForwardKinematics(ctx.model->shape, theta), {}, {}, {}, {}, {}, {}, {}};
  in.centres = GaussianCentres(*ctx.model, in.pose);
  const int n = static_cast<int>(in.centres.size());
  if (ctx.visibility && ctx.visibility->size() != in.centres.size())
    throw std::invalid_argument("objective: visibility has " +
                                std::to_string(ctx.visibility->size()) + " weights for " +
                                std::to_string(n) + " model Gaussians");
  in.sigma_mm.resize(n), in.u_px.resize(n), in.v_px.resize(n), in.sigma_px.resize(n);
  in.depth_mm.resize(n), in.weight.resize(n);
  for (int j = 0; j < n; ++j) {
    in.sigma_mm[j] = ctx.model->gaussians[j].sigma_mm;
    const ModelProjection p = ProjectModelGaussian(*ctx.camera, in.centres[j], in.sigma_mm[j]);
    in.weight[j] = p.visible ? (ctx.visibility ? (*ctx.visibility)[j] : 1.0) : 0.0;
    in.u_px[j] = p.u_px, in.v_px[j] = p.v_px, in.sigma_px[j] = p.sigma_px;
    in.depth_mm[j] = p.depth_mm;
  }
  return in;
}

}  // namespace

ObjectiveTerms EvaluateObjective(const ObjectiveContext& ctx, const HandPose& theta,
                                 HandPose* gradient) {
  const ObjectiveOptions& opt = *ctx.options;
  const TermInput in = PoseModel(ctx, theta);
  const int n_model = static_cast<int>(in.centres.size());
  ObjectiveTerms t;
  TermGradient grad;
  if (gradient) grad.d_centre.assign(n_model, Eigen::Vector3d::Zero());
  for (size_t i = 0; i < kNumEnergyTerms; ++i) {
    if (!opt.terms[i].on) continue;
    t.value[i] = kEnergyTerms[i].evaluate(in, Factor(i, opt), gradient ? &grad : nullptr, t);
  }
  t.total = WeightedTotal(t, opt);
  if (!gradient) return t;

  // dE/dc_j through the kinematic chain: a translation moves c_j by itself, a joint
  // (or global) rotation about its axis through its pivot.
  *gradient = grad.d_theta;
  std::array<int, 10> params;
  for (int j = 0; j < n_model; ++j) {
    const Eigen::Vector3d& g = grad.d_centre[j];
    if (g.isZero(0)) continue;
    const int n = ParamsMovingBone(ctx.model->gaussians[j].bone, params);
    for (int k = 0; k < n; ++k) {
      const int p = params[k];
      (*gradient)[p] += p < 3 ? g[p]
                              : in.pose.axis_in_camera[p].dot(
                                    (in.centres[j] - in.pose.pivot_in_camera[p]).cross(g));
    }
  }
  return t;
}

double EvaluateTerm(const ObjectiveContext& ctx, const HandPose& theta, size_t term,
                    ObjectiveTerms* out) {
  ObjectiveTerms unused;
  return kEnergyTerms.at(term).evaluate(PoseModel(ctx, theta), Factor(term, *ctx.options), nullptr,
                                        out ? *out : unused);
}

}  // namespace handtrack
