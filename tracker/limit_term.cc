// E_lim (objective.h): the squared excess of the 20 joint angles over their limits (rad^2).
#include "tracker/energy_terms.h"
#include "tracker/term_input.h"

namespace handtrack {

double LimitTerm(const TermInput& in, double factor, TermGradient* gradient, ObjectiveTerms&) {
  const auto& limits = JointLimits();
  double lim = 0;
  for (int p = kNumGlobalParams; p < kNumPoseParams; ++p) {
    const double angle = in.theta[p];
    const double excess = angle > limits[p].hi_rad   ? angle - limits[p].hi_rad
                          : angle < limits[p].lo_rad ? angle - limits[p].lo_rad
                                                     : 0.0;
    lim += excess * excess;
    if (gradient) gradient->d_theta[p] += factor * 2 * excess;
  }
  return lim;
}

}  // namespace handtrack
