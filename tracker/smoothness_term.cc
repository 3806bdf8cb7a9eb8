// E_smo (objective.h): the mean over the 26 parameters of the squared second difference
// of the pose over three frames (translations times smoothness.translation_per_mm); of the
// global rotation, the change of its angular velocity log(R_{t-1}^T R_t). Zero without two
// past poses.
#include "tracker/energy_terms.h"
#include "tracker/term_input.h"

namespace handtrack {

double SmoothnessTerm(const TermInput& in, double factor, TermGradient* gradient, ObjectiveTerms&) {
  const ObjectiveContext& ctx = in.ctx;
  if (!ctx.previous || !ctx.previous2) return 0;
  const double per_mm = ctx.options->smo_translation_per_mm;
  constexpr double kMean = 1.0 / kNumPoseParams;
  const HandPose velocity = Difference(in.theta, *ctx.previous);
  HandPose acc = velocity - Difference(*ctx.previous, *ctx.previous2);
  acc.head<3>() *= per_mm;
  if (gradient) {
    HandPose d_acc = 2 * kMean * acc;  // dE_smo / d theta, through acc
    d_acc.head<3>() *= per_mm;
    d_acc.segment<3>(3) = InverseLeftJacobian(velocity.segment<3>(3)) * d_acc.segment<3>(3);
    gradient->d_theta += factor * d_acc;
  }
  return kMean * acc.squaredNorm();
}

}  // namespace handtrack
