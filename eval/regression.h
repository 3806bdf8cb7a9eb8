// The short accuracy regression run that `make test` makes against committed reference
// figures (results/synthdexter/regression.json): the first frames of every sequence,
// tracker with the default config.
//
// The run is deterministic, so the comparison is strict: it must be the same data (hash),
// the same sequences with the same frame counts, and every mean error within a rounding
// margin of the reference, up or down. A deliberate change, an improvement too, updates
// the reference in the same commit (`handtrack regress ... --update`).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/evaluation.h"

namespace handtrack::eval {

struct RegressionLimits {
  // Fail when a sequence's mean error moves by more than this either way: more than
  // rounding, on the same data, is a change of the method.
  double error_abs_mm = 0.3;
  double frame_time_ratio = 3.0;  // fail when the median frame time exceeds this x the reference
};

struct RegressionCheck {
  bool passed = true;
  std::vector<std::string> lines;     // every check, passed or failed
  std::vector<std::string> failures;  // the failed ones, each naming the cause (and sequence)
};

// Reference figures of a run (its first method), everything CompareWithReference needs:
//   {"method", "git", "dataset", "dataset_hash",
//    "frames_per_sequence": the --frames it ran with (-1 = all),
//    "frame_ms_median",
//    "sequences": {name: {"frames": frames run, "mean_error_mm"}, ...}}
nlohmann::json RegressionReference(const EvalRun& run, int frames_per_sequence);

// Checks a run (its first method, made with --frames `frames_per_sequence`) against a
// reference. Fails, naming the cause and where there is one the sequence, when: the
// reference lacks a figure (e.g. one written before the per-sequence frame counts were
// recorded: regenerate it with --update); the method or the dataset hash differs;
// frames_per_sequence differs; a reference sequence is missing from the run, or the run has
// one the reference has not; a sequence's frame count differs; a sequence's mean error
// moves by more than limits.error_abs_mm either way (or is not finite); the median frame
// time exceeds limits.frame_time_ratio x the reference's. Never throws on a malformed
// reference: that is a failure too.
RegressionCheck CompareWithReference(const EvalRun& run, int frames_per_sequence,
                                     const nlohmann::json& reference,
                                     const RegressionLimits& limits = {});

}  // namespace handtrack::eval
