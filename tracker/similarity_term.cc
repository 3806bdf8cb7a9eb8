// E_sim (objective.h): the overlap of the image mixture and the projected model, each
// model Gaussian against the image Gaussians in its depth window (the others contribute
// nothing); with sim.clamp each image Gaussian explained once at most; with
// sim.model_self_term minus the model's own projected overlap (and, with two hands, its
// overlap with the other hand: other_hand.h).
#include <numbers>

#include "tracker/energy_terms.h"
#include "tracker/pair_sums.h"
#include "tracker/term_input.h"

namespace handtrack {

double SimilarityTerm(const TermInput& in, double factor, TermGradient* gradient, ObjectiveTerms&) {
  using Eigen::ArrayXd;
  using Eigen::Index;
  const ObjectiveOptions& opt = *in.ctx.options;
  const ImageMixture& image = *in.ctx.image;
  const CameraIntrinsics& cam = *in.ctx.camera;
  const int n_model = static_cast<int>(in.centres.size());
  const Index n_image = image.depth_mm.size();
  const bool want_grad = gradient != nullptr;
  const double sim_scale = image.self_overlap > 0 ? 1.0 / image.self_overlap : 0.0;
  const double focal = cam.MeanFocal();
  constexpr double kTwoPi = 2 * std::numbers::pi;
  const ArrayXd &pu = in.u_px, &pv = in.v_px, &ps = in.sigma_px, &pd = in.depth_mm,
                &sig = in.sigma_mm, &vis = in.weight;
  double sim = 0;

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
    sim += (opt.sim_model_self_term ? 2.0 : 1.0) * explained.min(self).sum() * sim_scale;
  }

  // The model's own projected overlap (with a depth window between model Gaussians),
  // subtracted twice-weighted from E_sim when enabled: E_sim = (2 E(C_I, C_h) - E(C_h, C_h))
  // / E(C_I, C_I), an L2 distance between the mixtures up to a constant.
  // dE_sim/d(u, v, s, d) of each projected model Gaussian from this term:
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
    if (in.ctx.other_hand) {
      // The pairs of this hand and the other (other_hand.h), each counted twice, with the
      // same 2D overlap and depth window as the pairs above.
      const OtherHand& other = *in.ctx.other_hand;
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
    sim -= self * sim_scale;
  }

  // Each model Gaussian against the image Gaussians in its depth window.
  for (int j = 0; j < n_model; ++j) {
    if (!vis[j]) continue;
    const Eigen::Vector3d& c = in.centres[j];
    const double inv_z = 1.0 / c.z();
    const double window = 2 * sig[j];
    const auto [lo, hi] = DepthRun(image, pd[j] - window, pd[j] + window);
    const PairSums sums =
        SumOverRun(image, keep.data(), lo, hi, {pu[j], pv[j], ps[j], pd[j], window}, want_grad);
    if (!opt.sim_clamp) sim += cross_factor * (vis[j] * sums.sim) * sim_scale;
    if (!want_grad) continue;
    // dE/d(u, v, s, d) of this Gaussian, then through the projection to dE/dc.
    const double k = factor * sim_scale * cross_factor * vis[j];
    const double e_u = k * sums.d_u + factor * self_u[j], e_v = k * sums.d_v + factor * self_v[j];
    const double e_s = k * sums.d_s + factor * self_s[j], e_d = k * sums.d_d + factor * self_d[j];
    gradient->d_centre[j] += Eigen::Vector3d(
        e_u * cam.fx * inv_z, e_v * cam.fy * inv_z,
        -(e_u * cam.fx * c.x() + e_v * cam.fy * c.y() + e_s * sig[j] * focal) * inv_z * inv_z +
            e_d);
  }
  return sim;
}

}  // namespace handtrack
