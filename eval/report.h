// Result files of an evaluation run: summary.json, per_frame.csv and report.md.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "eval/evaluation.h"

namespace handtrack::eval {

// summary.json: {"dataset", "dataset_hash", "git", "config", "sequences": {NAME: {"frames",
// "valid_frames", "mean_error_mm", "pct_below_mm": {"15","20","25","30"}, "frame_ms":
// {"median","p95"}}}, "overall": {...}, "methods": {NAME: {"config", "sequences",
// "overall"}}}. The top-level "config", "sequences" and "overall" are the primary
// (first) method's; "methods" repeats them for every method, the primary included.
nlohmann::json SummaryJson(const EvalRun& run);

// A score's "pct_below_mm" of summary.json: {"15", "20", "25", "30"} (kErrorThresholdsMm).
nlohmann::json PctBelowJson(const SequenceScore& score);

// Creates out_dir (and its parents) and checks that a file can be written in it; throws
// std::runtime_error naming the folder and the problem. The commands call it before they
// start, so that an unwritable output folder stops a run before its work, not after.
// Nothing in the folder is removed but the temporary files of a killed run's atomic
// writes: a batch resumes from what it holds (batch.h).
void PrepareOutputFolder(const std::filesystem::path& out_dir);

// Writes summary.json, per_frame.csv and report.md into out_dir (created if missing).
// Throws std::runtime_error naming the file when it cannot be written.
void WriteEvalOutputs(const EvalRun& run, const std::filesystem::path& out_dir);

}  // namespace handtrack::eval
