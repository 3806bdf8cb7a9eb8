// The short accuracy regression run that `make test` makes against committed reference
// figures (results/synthdexter/regression.json): the first frames of every sequence,
// tracker with the default config.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/evaluation.h"

namespace handtrack::eval {

struct RegressionLimits {
  double error_abs_mm = 1.0;      // fail when the error rises by more than this
  double error_rel = 0.10;        // or by more than this fraction, whichever is larger
  double frame_time_ratio = 3.0;  // fail when the median frame time exceeds this x the reference
};

struct RegressionCheck {
  bool passed = true;
  std::vector<std::string> lines;     // one per sequence and one for the frame time
  std::vector<std::string> failures;  // the failing ones, naming the sequence
};

// Reference figures of a run: per sequence the mean error, and the median frame time.
nlohmann::json RegressionReference(const EvalRun& run, int frames_per_sequence);

RegressionCheck CompareWithReference(const EvalRun& run, const nlohmann::json& reference,
                                     const RegressionLimits& limits = {});

}  // namespace handtrack::eval
