// A tracked frame's iterations by L-BFGS (optimizer.lbfgs_memory > 0): quasi-Newton steps
// on E from the gradient alone, which the per-parameter rule (gradient_ascent.h) lacks: it
// moves each parameter by its own step along the sign of its derivative, and needs more
// iterations where parameters are coupled (a finger's joints, the hand's translation and
// rotation).
//
// Maximises E in coordinates scaled by the parameters' base steps (BaseSteps: mm and rad
// never share a norm). Without pairs the direction is the scaled gradient with its largest
// component 1 (each parameter at most one base step, as the per-parameter rule's first
// step); with pairs, the two-loop recursion over the last `lbfgs_memory` pairs of steps
// and gradient changes (a pair whose curvature is not positive is not kept). Each
// direction is capped at lbfgs_max_step base steps in any parameter and searched back
// from its full length, halving up to 4 times, until E rises by the Armijo rule; a
// direction that finds no such point forgets the pairs (the next is the gradient's).
// Every evaluation of E counts as an iteration: at least `iterations`, then on while the
// best E rises by more than converge_tol over the last 3 directions, up to max_iterations,
// or until the gradient's own direction finds nothing; the best pose seen is returned.
// (With a fixed count, max_iterations <= iterations, the tracker keeps the per-parameter
// rule: hand_tracker.cc.)
#pragma once

#include <deque>

#include "tracker/gradient_ascent.h"

namespace handtrack {

// One correction pair, in scaled coordinates, of f = -E: a step and the change of the
// gradient over it.
struct LbfgsPair {
  HandPose step, gradient_change;
};

// Its `steps` are the base steps (it keeps none of its own to carry). `carried` (may be
// null): the pairs to start from, oldest first (a tracked frame's: the last frame's, E's
// curvature changing little from frame to frame), and on return the run's last ones.
AscentResult LbfgsAscent(const ObjectiveContext& context, const HandPose& start,
                         const OptimizerOptions& options, int iterations, int max_iterations,
                         std::deque<LbfgsPair>* carried = nullptr);

}  // namespace handtrack
