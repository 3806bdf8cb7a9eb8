// The evaluated methods' fingertips in the prediction format (datasets/prediction_text.h),
// so that `handtrack score` can score them again, or another harness read them:
//
//   <out>/predictions/<method>/<sequence>.txt   per frame the 5 fingertips as joints 1..5
//                                               (thumb, index, middle, ring, little; mm,
//                                               camera frame, the labels' axes as scored)
//
// and where a side decides what a hand is scored against (score.h's layout):
//
//   <out>/predictions/<method>/right/<sequence>.txt, .../left/<sequence>.txt
//       a two-hand method: each hand, on every sequence; a method of one hand that says
//       its side: on a sequence that labels two hands, the hand in its side's folder (when
//       every frame says the same side)
//
// `handtrack score --data DATA --pred <out>/predictions/<method>` then reproduces the
// method's figures, each hand's too (tests/cli_test.cc, score_test.cc and
// two_hand_eval_test.cc hold them equal).
#pragma once

#include <filesystem>

#include "eval/evaluation.h"

namespace handtrack::eval {

// Throws DataError naming the file when it cannot be written.
void WritePredictions(const EvalRun& run, const std::filesystem::path& out_dir);

}  // namespace handtrack::eval
