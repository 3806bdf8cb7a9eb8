#include "tracker/gradient_ascent.h"

#include <algorithm>
#include <array>

namespace handtrack {
namespace {

struct Group {
  int first, count;
  double base_step;
};

std::array<Group, 7> Groups(const OptimizerOptions& o) {
  std::array<Group, 7> g{};
  g[0] = {0, 3, o.step_translation_mm};
  g[1] = {3, 3, o.step_global_rotation_rad};
  for (int f = 0; f < kNumFingers; ++f) g[2 + f] = {FingerParam(f, 0), 4, o.step_finger_rad};
  return g;
}

}  // namespace

HandPose BaseSteps(const OptimizerOptions& options) {
  HandPose steps;
  for (const Group& g : Groups(options)) steps.segment(g.first, g.count).setConstant(g.base_step);
  return steps;
}

namespace {

// Per-parameter steps: each parameter moves by its own step along the sign of its
// derivative; the step grows while the sign holds (E keeps improving that way) and shrinks
// when it flips (the last step overshot). Every evaluation is a step; the best pose seen
// is returned.
AscentResult PerParameterAscent(const ObjectiveContext& ctx, const HandPose& start,
                                const OptimizerOptions& options, int iterations,
                                const HandPose* carried_steps, int max_iterations) {
  AscentResult r;
  HandPose theta = start, grad, last_grad = HandPose::Zero(), step = BaseSteps(options);
  if (carried_steps) step = carried_steps->cwiseMax(options.carry_floor * step).cwiseMin(step);
  r.theta = start;
  r.terms = EvaluateObjective(ctx, theta, &grad);
  const int last = std::max(iterations, max_iterations);
  // The best total after each of the last kConvergeWindow iterations, iteration j in slot
  // j % kConvergeWindow.
  constexpr int kConvergeWindow = 3;
  std::array<double, kConvergeWindow> best_after{};
  for (int it = 0; it < last; ++it) {
    HandPose delta;
    for (int p = 0; p < kNumPoseParams; ++p) {
      const double agreement = grad[p] * last_grad[p];
      if (agreement > 0) step[p] *= options.step_grow;
      if (agreement < 0) step[p] *= options.step_shrink;
      delta[p] = grad[p] > 0 ? step[p] : (grad[p] < 0 ? -step[p] : 0.0);
    }
    theta = Retract(theta, delta);
    last_grad = grad;
    // The last evaluation's gradient would go unused.
    const ObjectiveTerms terms = EvaluateObjective(ctx, theta, it + 1 < last ? &grad : nullptr);
    ++r.iterations;
    if (terms.total > r.terms.total) r.theta = theta, r.terms = terms, ++r.accepted;
    // Past the fixed iterations, on while the best E still rises by converge_tol over the
    // last kConvergeWindow iterations (the slot holds iteration it - kConvergeWindow's).
    double& window_ago = best_after[it % kConvergeWindow];
    const bool converged =
        it + 1 > kConvergeWindow && r.terms.total - window_ago < options.converge_tol;
    window_ago = r.terms.total;
    if (it + 1 >= iterations && converged) break;
  }
  r.steps = step;
  return r;
}

}  // namespace

AscentResult MaximiseObjective(const ObjectiveContext& ctx, const HandPose& start,
                               const OptimizerOptions& options, int iterations,
                               const HandPose* carried_steps, int max_iterations) {
  if (options.per_parameter_steps)
    return PerParameterAscent(ctx, start, options, iterations, carried_steps, max_iterations);
  AscentResult r;
  r.theta = start;
  HandPose grad;
  r.terms = EvaluateObjective(ctx, r.theta, &grad);
  const std::array<Group, 7> groups = Groups(options);
  double lambda = 1.0;
  for (int it = 0; it < iterations; ++it) {
    HandPose delta = HandPose::Zero();
    for (const Group& g : groups) {
      const double norm = grad.segment(g.first, g.count).norm();
      if (norm > 0)
        delta.segment(g.first, g.count) =
            (lambda * g.base_step / norm) * grad.segment(g.first, g.count);
    }
    const HandPose candidate = Retract(r.theta, delta);
    HandPose candidate_grad;
    const ObjectiveTerms terms = EvaluateObjective(ctx, candidate, &candidate_grad);
    ++r.iterations;
    if (terms.total > r.terms.total) {
      r.theta = candidate, r.terms = terms, grad = candidate_grad;
      ++r.accepted;
      lambda *= options.step_grow;
    } else {
      lambda *= options.step_shrink;
    }
  }
  return r;
}

}  // namespace handtrack
