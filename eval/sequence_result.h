// One method's finished run of one sequence as a file of its own, written as soon as the
// run is done: a batch (batch.h) that is killed midway, e.g. a pre-empted cluster job,
// keeps every (configuration, sequence) result it finished, and the same command run
// again takes them back instead of running them again.
//
// The file holds all that the result files (report.h) need of the run: per frame what the
// method gave (fingertips, model pose, times, diagnostics) and the errors against the
// labels, the method's info, and the sequence as the run read it (SequenceInfo); and
// where it came from (ResultOrigin), so that a result is taken back only into a run that
// would have made the same one. JSON on one line, numbers in their shortest round-trip
// form (read back bit for bit), written atomically (datasets/file_io.h).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "datasets/dexter_reader.h"
#include "eval/evaluation.h"

namespace handtrack::eval {

struct ResultOrigin {
  nlohmann::json config;           // the method's (Method::config)
  std::string dataset_hash;        // DatasetHash of the data folder
  std::string program;             // ProgramHash: the code that ran
  std::string git;                 // GitRevision: recorded, not compared (the program is)
  datasets::SequenceOptions read;  // --max-frames, --label-axes
};

// <config_dir>/sequences/<sequence>.json
std::filesystem::path SequenceResultFile(const std::filesystem::path& config_dir,
                                         const std::string& sequence);

// Throws datasets::DataError naming the file when it cannot be written.
void WriteSequenceResult(const std::filesystem::path& file, const ResultOrigin& origin,
                         const SequenceInfo& sequence, const SequenceRun& run);

struct SavedResult {
  std::optional<FinishedRun> run;  // scored again from its errors; empty when not usable
  std::string mismatch;            // else why: what differs from `origin`, or the file's fault
};

// The run saved in `file` if it was made with `origin` (all but git) for the sequence the
// file is named after.
SavedResult ReadSequenceResult(const std::filesystem::path& file, const ResultOrigin& origin);

}  // namespace handtrack::eval
