// E_col (objective.h): the 3D overlap of the pairs of model Gaussians on different
// fingers, every sigma times collision.sigma_scale, over the model's self-overlap; with
// two hands also every pair of this hand's and the other hand's Gaussians (other_hand.h).
// out.col_self: without those pairs, the fingers in each other.
#include "tracker/energy_terms.h"
#include "tracker/pair_sums.h"
#include "tracker/term_input.h"

namespace handtrack {

double CollisionTerm(const TermInput& in, double factor, TermGradient* gradient,
                     ObjectiveTerms& out) {
  using Eigen::ArrayXd;
  const ObjectiveOptions& opt = *in.ctx.options;
  const int n_model = static_cast<int>(in.centres.size());
  const bool want_grad = gradient != nullptr;
  const double col_scale = 1.0 / in.ctx.model_self_overlap;
  ArrayXd cx(n_model), cy(n_model), cz(n_model), finger(n_model);
  for (int j = 0; j < n_model; ++j)
    cx[j] = in.centres[j].x(), cy[j] = in.centres[j].y(), cz[j] = in.centres[j].z(),
    finger[j] = in.ctx.model->gaussians[j].finger;
  const ArrayXd sc2 = (opt.collision_sigma_scale * in.sigma_mm).square();
  ArrayXd col_x = ArrayXd::Zero(n_model), col_y = ArrayXd::Zero(n_model),
          col_z = ArrayXd::Zero(n_model);  // factor x dE_col/dc
  double col = col_scale * CollisionOverlaps(n_model, cx.data(), cy.data(), cz.data(), sc2.data(),
                                             finger.data(), want_grad, factor * col_scale,
                                             col_x.data(), col_y.data(), col_z.data());
  out.col_self = col;
  if (in.ctx.other_hand) {
    const OtherHand& other = *in.ctx.other_hand;
    const int n_other = static_cast<int>(other.centre_in_camera.size());
    const double kappa2 = opt.collision_sigma_scale * opt.collision_sigma_scale;
    ArrayXd ox(n_other), oy(n_other), oz(n_other), ovar(n_other);
    for (int k = 0; k < n_other; ++k) {
      ox[k] = other.centre_in_camera[k].x(), oy[k] = other.centre_in_camera[k].y();
      oz[k] = other.centre_in_camera[k].z();
      ovar[k] = kappa2 * other.sigma_mm[k] * other.sigma_mm[k];
    }
    col += col_scale * CrossCollisionOverlaps(n_model, cx.data(), cy.data(), cz.data(), sc2.data(),
                                              n_other, ox.data(), oy.data(), oz.data(), ovar.data(),
                                              want_grad, factor * col_scale, col_x.data(),
                                              col_y.data(), col_z.data());
  }
  if (want_grad) {
    for (int j = 0; j < n_model; ++j)
      gradient->d_centre[j] += Eigen::Vector3d(col_x[j], col_y[j], col_z[j]);
  }
  return col;
}

}  // namespace handtrack
