// E_tip (objective.h): each fingertip candidate found in the data (tip_extrema.h) pulls the
// model's fingertip Gaussian nearest to it, as far as the model does not cover it yet: the
// mean over candidates e of s(g_near) rho(g_tip), where g is a model Gaussian's gap to e
// (|c - e| - sigma) and g_near the smallest of any model Gaussian's. rho(x) = 0 up to 0,
// (x / kTipReachMm)^2 up to kTipReachMm and 1 beyond, where it pulls no more (a knuckle,
// the held object, a finger the model lacks); s rises smoothly from 0 at a gap of
// kExplainedMm (the model covers e) to 1 at twice that.
#include <limits>

#include "tracker/energy_terms.h"
#include "tracker/term_input.h"

namespace handtrack {

inline constexpr double kTipReachMm = 30;
inline constexpr double kExplainedMm = 5;

double TipTerm(const TermInput& in, double factor, TermGradient* gradient, ObjectiveTerms&) {
  const std::vector<Eigen::Vector3d>* extrema = in.ctx.tip_extrema;
  if (!extrema || extrema->empty()) return 0;
  const std::array<int, kNumFingers>& tips = in.ctx.model->tip_gaussian;
  double sum = 0;
  const double scale = 1.0 / static_cast<double>(extrema->size());
  const int n_model = static_cast<int>(in.centres.size());
  for (const Eigen::Vector3d& e : *extrema) {
    int near = 0;
    double near_gap = std::numeric_limits<double>::infinity();
    for (int j = 0; j < n_model; ++j) {
      const double gap = (in.centres[j] - e).norm() - in.sigma_mm[j];
      if (gap < near_gap) near_gap = gap, near = j;
    }
    const double u = (near_gap - kExplainedMm) / kExplainedMm;
    if (u <= 0) continue;
    const double s = u >= 1 ? 1 : u * u * (3 - 2 * u);
    const double ds = u >= 1 ? 0 : 6 * u * (1 - u) / kExplainedMm;  // ds / d g_near
    int best = tips[0];
    for (const int j : tips)
      if ((in.centres[j] - e).squaredNorm() < (in.centres[best] - e).squaredNorm()) best = j;
    const Eigen::Vector3d d = in.centres[best] - e;
    const double t = std::min((d.norm() - in.sigma_mm[best]) / kTipReachMm, 1.0);  // > 0
    const double rho = t * t, drho = t < 1 ? 2 * t / kTipReachMm : 0;
    sum += scale * s * rho;
    if (!gradient) continue;
    gradient->d_centre[best] += factor * scale * s * drho * d.normalized();
    gradient->d_centre[near] += factor * scale * rho * ds * (in.centres[near] - e).normalized();
  }
  return sum;
}

}  // namespace handtrack
