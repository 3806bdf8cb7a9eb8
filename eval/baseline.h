// The do-nothing baseline: an open-hand rest pose of the default model held at the
// centroid of the first frame's hand blob for the whole sequence. It shows what doing
// nothing scores, and stays as a row in every report.
#pragma once

#include "eval/method.h"

namespace handtrack::eval {

Method RestPoseBaseline(double near_mm = 150, double far_mm = 600);

}  // namespace handtrack::eval
