#include "tracker/lbfgs_ascent.h"

#include <algorithm>
#include <deque>
#include <vector>

namespace handtrack {
namespace {

constexpr double kArmijo = 1e-4;  // of the directional derivative
constexpr int kHalvings = 4;      // tries per direction
constexpr int kConvergeWindow = 3;

// -H g by the two-loop recursion; the scaled gradient with its largest component 1 when
// there are no pairs.
HandPose Direction(const std::deque<LbfgsPair>& pairs, const HandPose& g) {
  HandPose q = g;
  if (pairs.empty()) {
    const double largest = q.cwiseAbs().maxCoeff();
    return largest > 0 ? HandPose(-q / largest) : HandPose(HandPose::Zero());
  }
  std::vector<double> a(pairs.size());
  for (size_t i = pairs.size(); i-- > 0;) {
    a[i] = pairs[i].step.dot(q) / pairs[i].gradient_change.dot(pairs[i].step);
    q -= a[i] * pairs[i].gradient_change;
  }
  const LbfgsPair& newest = pairs.back();
  q *= newest.step.dot(newest.gradient_change) / newest.gradient_change.squaredNorm();
  for (size_t i = 0; i < pairs.size(); ++i) {
    const double b = pairs[i].gradient_change.dot(q) / pairs[i].gradient_change.dot(pairs[i].step);
    q += (a[i] - b) * pairs[i].step;
  }
  return -q;
}

}  // namespace

AscentResult LbfgsAscent(const ObjectiveContext& ctx, const HandPose& start,
                         const OptimizerOptions& options, int iterations, int max_iterations,
                         std::deque<LbfgsPair>* carried) {
  const HandPose scale = BaseSteps(options);
  AscentResult r;
  r.theta = start;
  r.steps = scale;
  HandPose grad;
  r.terms = EvaluateObjective(ctx, start, &grad);
  HandPose theta = start;                  // the iterate (the best pose seen is r.theta)
  HandPose g = -scale.cwiseProduct(grad);  // of -E, scaled
  double f = -r.terms.total;
  std::deque<LbfgsPair> pairs;
  if (carried) pairs = std::move(*carried);
  while (static_cast<int>(pairs.size()) > options.lbfgs_memory) pairs.pop_front();
  std::vector<double> best_after;  // the best E after each direction
  const int last = std::max(iterations, max_iterations);
  while (r.iterations < last) {
    HandPose d = Direction(pairs, g);
    if (!(d.dot(g) < 0)) {  // not a descent direction: the gradient again
      pairs.clear();
      d = Direction(pairs, g);
      if (!(d.dot(g) < 0)) break;  // a zero gradient
    }
    const double largest = d.cwiseAbs().maxCoeff();
    if (largest > options.lbfgs_max_step) d *= options.lbfgs_max_step / largest;
    bool moved = false;
    double length = 1;
    for (int t = 0; t < kHalvings && r.iterations < last; ++t, length *= 0.5) {
      const HandPose candidate = Retract(theta, length * scale.cwiseProduct(d));
      HandPose candidate_grad;
      const ObjectiveTerms terms = EvaluateObjective(ctx, candidate, &candidate_grad);
      ++r.iterations;
      if (terms.total > r.terms.total) r.theta = candidate, r.terms = terms, ++r.accepted;
      // Not enough rise by the Armijo rule (nor a NaN E): shorter.
      if (!(-terms.total <= f + kArmijo * length * d.dot(g))) continue;
      const HandPose g_new = -scale.cwiseProduct(candidate_grad);
      LbfgsPair pair{length * d, g_new - g};
      if (pair.step.dot(pair.gradient_change) > 1e-12) {
        pairs.push_back(std::move(pair));
        if (static_cast<int>(pairs.size()) > options.lbfgs_memory) pairs.pop_front();
      }
      theta = candidate, g = g_new, f = -terms.total;
      moved = true;
      break;
    }
    if (!moved) {
      // Not even the gradient's direction rises: nothing is left to try.
      if (pairs.empty() && r.iterations >= iterations) break;
      pairs.clear();
    }
    best_after.push_back(r.terms.total);
    // Past the fixed count, on while the best E still rises by converge_tol over the last
    // kConvergeWindow directions.
    const size_t n = best_after.size();
    if (r.iterations >= iterations && n > kConvergeWindow &&
        r.terms.total - best_after[n - 1 - kConvergeWindow] < options.converge_tol)
      break;
  }
  if (carried) *carried = std::move(pairs);
  return r;
}

}  // namespace handtrack
