// The objective's analytic gradient against central finite differences, shared by the
// objective tests of one hand, a left hand and two hands.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tracker/objective.h"

namespace handtrack::testing_gradient {

// Checks dE/d delta against central differences of E(Retract(theta, +-h e_p)), per
// parameter (the global rotation stepped in its tangent space, as the optimiser does).
inline void ExpectGradientMatches(const ObjectiveContext& ctx, const HandPose& theta,
                                  double tolerance = 1e-4) {
  HandPose analytic;
  EvaluateObjective(ctx, theta, &analytic);
  HandPose numeric;
  for (int p = 0; p < kNumPoseParams; ++p) {
    const double h = p < 3 ? 1e-5 : 1e-7;
    const HandPose step = h * HandPose::Unit(p);
    numeric[p] = (EvaluateObjective(ctx, Retract(theta, step)).total -
                  EvaluateObjective(ctx, Retract(theta, -step)).total) /
                 (2 * h);
  }
  const double scale = numeric.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0) << "the term is flat here: the test would prove nothing";
  for (int p = 0; p < kNumPoseParams; ++p) {
    EXPECT_NEAR(analytic[p], numeric[p], tolerance * std::max(std::abs(numeric[p]), 1e-2 * scale))
        << "parameter " << p << " (" << PoseParamName(p) << ")";
  }
}

}  // namespace handtrack::testing_gradient
