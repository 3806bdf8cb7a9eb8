// The evaluated methods' fingertips in the prediction format (datasets/prediction_text.h),
// so that `handtrack score` can score them again, or another harness read them:
//
//   <out>/predictions/<method>/<sequence>.txt   per frame the 5 fingertips as joints 1..5
//                                               (thumb, index, middle, ring, little; mm,
//                                               camera frame, the labels' axes as scored)
//
// `handtrack score --data DATA --pred <out>/predictions/<method>` then reproduces the
// method's figures (tests/cli_test.cc holds them equal).
#pragma once

#include <filesystem>

#include "eval/evaluation.h"

namespace handtrack::eval {

// Throws DataError naming the file when it cannot be written.
void WritePredictions(const EvalRun& run, const std::filesystem::path& out_dir);

}  // namespace handtrack::eval
