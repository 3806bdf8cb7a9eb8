// E_tip (objective.h): each fingertip candidate found in the data (tip_extrema.h) that no
// model Gaussian reaches (within its sigma + tip.explained_mm: the model already covers it)
// pulls the model's fingertip Gaussian nearest to it: the mean over candidates of
// rho(|c_f - e| - sigma_f), rho(x) = 0 up to 0, (x / tip.reach_mm)^2 up to tip.reach_mm and
// 1 beyond, where it pulls no more (a knuckle, the held object, a finger the model lacks).
#include "tracker/energy_terms.h"
#include "tracker/term_input.h"

namespace handtrack {

double TipTerm(const TermInput& in, double factor, TermGradient* gradient, ObjectiveTerms&) {
  const std::vector<Eigen::Vector3d>* extrema = in.ctx.tip_extrema;
  if (!extrema || extrema->empty()) return 0;
  const std::array<int, kNumFingers>& tips = in.ctx.model->tip_gaussian;
  const double explained_mm = in.ctx.options->tip_explained_mm;
  const double reach_mm = in.ctx.options->tip_reach_mm;
  double sum = 0;
  const double scale = 1.0 / static_cast<double>(extrema->size());
  const int n_model = static_cast<int>(in.centres.size());
  for (const Eigen::Vector3d& e : *extrema) {
    // Explained already: some model Gaussian's sphere reaches it.
    bool explained = false;
    for (int j = 0; j < n_model && !explained; ++j) {
      const double reach = in.sigma_mm[j] + explained_mm;
      explained = (in.centres[j] - e).squaredNorm() <= reach * reach;
    }
    if (explained) continue;
    int best = tips[0];
    for (const int j : tips)
      if ((in.centres[j] - e).squaredNorm() < (in.centres[best] - e).squaredNorm()) best = j;
    const Eigen::Vector3d d = in.centres[best] - e;
    const double gap = d.norm() - in.sigma_mm[best];
    if (gap <= 0) continue;
    if (gap >= reach_mm) {
      sum += scale;
      continue;
    }
    const double t = gap / reach_mm;
    sum += scale * t * t;
    if (gradient) gradient->d_centre[best] += factor * scale * (2 * t / reach_mm) * d.normalized();
  }
  return sum;
}

}  // namespace handtrack
