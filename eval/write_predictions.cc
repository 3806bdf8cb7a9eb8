#include "eval/write_predictions.h"

#include <fmt/format.h>

#include "datasets/prediction_text.h"

namespace handtrack::eval {

void WritePredictions(const EvalRun& run, const std::filesystem::path& out_dir) {
  for (const MethodRun& m : run.methods) {
    const std::filesystem::path dir = out_dir / "predictions" / m.name;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
      throw datasets::DataError(
          fmt::format("{}: cannot create the folder: {}", dir.string(), ec.message()));
    }
    for (const SequenceRun& s : m.sequences) {
      std::vector<datasets::JointsFrame> frames;
      frames.reserve(s.frames.size());
      for (const MethodFrame& f : s.frames)
        frames.emplace_back(f.tips_in_camera.begin(), f.tips_in_camera.end());
      datasets::WritePredictionText(dir / (s.name + ".txt"), frames);
    }
  }
}

}  // namespace handtrack::eval
