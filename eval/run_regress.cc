#include "eval/run_regress.h"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "datasets/file_io.h"
#include "eval/evaluation.h"
#include "eval/regression.h"
#include "eval/tracker_method.h"

namespace handtrack::eval {
namespace {

nlohmann::json ReadReference(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the reference file", file));
  nlohmann::json reference = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (reference.is_discarded()) throw std::runtime_error(fmt::format("{}: not valid JSON", file));
  return reference;
}

}  // namespace

int RunRegressCommand(const RegressCommandOptions& o) {
  // Read before the run, so that a missing or broken reference fails at once.
  const nlohmann::json reference = o.update ? nlohmann::json() : ReadReference(o.reference_file);
  EvalOptions options;
  options.data_dir = o.data_dir;
  options.source_dir = o.source_dir;
  options.read.max_frames = o.frames;
  options.progress = false;
  const auto run = RunEvaluation(options, {TrackerMethod(TrackerConfig{})});
  if (o.update) {
    datasets::WriteFileAtomically(o.reference_file,
                                  RegressionReference(run, o.frames).dump(2) + "\n");
    fmt::print("regress: wrote the reference {}\n", o.reference_file);
    return 0;
  }
  const auto check = CompareWithReference(run, o.frames, reference);
  for (const std::string& line : check.lines) fmt::print("regress: {}\n", line);
  if (!check.passed) {
    fmt::print(stderr, "regress: FAILED against {}:\n", o.reference_file);
    for (const std::string& f : check.failures) fmt::print(stderr, "  {}\n", f);
    fmt::print(stderr,
               "A deliberate change updates the reference in the same commit: handtrack regress "
               "... --update\n");
    return 1;
  }
  fmt::print("regress: passed ({} frames per sequence)\n", o.frames);
  return 0;
}

}  // namespace handtrack::eval
