// Gradient ascent on E with an adaptive step length (in the style of Stoll et al. 2011).
//
// The parameters fall into groups (translation, global rotation, one group per finger);
// each step moves every group along its own normalised gradient by lambda times the
// group's base step (so mm and rad never mix). lambda grows by step_grow after a step that
// improves E and shrinks by step_shrink after one that does not, which is then undone.
#pragma once

#include "tracker/objective.h"

namespace handtrack {

struct AscentResult {
  HandPose theta;
  ObjectiveTerms terms;
  int iterations = 0;
  int accepted = 0;  // steps that improved E
  // Per-parameter steps: each parameter's step length after the last iteration.
  HandPose steps = HandPose::Zero();
};

// Each parameter's base step: step_translation_mm, step_global_rotation_rad or
// step_finger_rad by its group.
HandPose BaseSteps(const OptimizerOptions& options);

// carried_steps (per-parameter steps only; null for the base steps): the steps a
// previous run ended with, clamped to [step.carry_floor, 1] x the base steps.
// max_iterations > iterations (per-parameter steps only): past `iterations`, on until the
// best E rises by less than options.converge_tol over 3 iterations, or max_iterations.
AscentResult MaximiseObjective(const ObjectiveContext& context, const HandPose& start,
                               const OptimizerOptions& options, int iterations,
                               const HandPose* carried_steps = nullptr, int max_iterations = 0);

}  // namespace handtrack
