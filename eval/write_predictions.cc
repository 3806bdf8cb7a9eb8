#include "eval/write_predictions.h"

#include <algorithm>

#include "datasets/file_io.h"
#include "datasets/prediction_text.h"
#include "eval/hand_scores.h"

namespace handtrack::eval {
namespace {

datasets::JointsFrame Joints(const Fingertips& tips) { return {tips.begin(), tips.end()}; }

// The side that every frame gives its own hand; nullopt when one does not say or they differ.
std::optional<HandSide> CommonSide(const SequenceRun& s) {
  if (s.frames.empty() || !s.frames.front().side) return std::nullopt;
  const HandSide side = *s.frames.front().side;
  for (const MethodFrame& f : s.frames)
    if (f.side != side) return std::nullopt;
  return side;
}

}  // namespace

void WritePredictions(const EvalRun& run, const std::filesystem::path& out_dir) {
  for (const MethodRun& m : run.methods) {
    const std::filesystem::path dir = out_dir / "predictions" / m.name;
    datasets::CreateFolder(dir);
    for (size_t k = 0; k < m.sequences.size(); ++k) {
      const SequenceRun& s = m.sequences[k];
      const bool two_hands =
          !s.frames.empty() && std::all_of(s.frames.begin(), s.frames.end(),
                                           [](const auto& f) { return f.side && f.second_hand; });
      if (two_hands) {
        for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
          std::vector<datasets::JointsFrame> frames;
          for (const MethodFrame& f : s.frames) frames.push_back(Joints(*HandTips(f, side)));
          const std::filesystem::path side_dir = dir / std::string(HandSideName(side));
          datasets::CreateFolder(side_dir);
          datasets::WritePredictionText(side_dir / (s.name + ".txt"), frames);
        }
        continue;
      }
      std::vector<datasets::JointsFrame> frames;
      for (const MethodFrame& f : s.frames) frames.push_back(Joints(f.tips_in_camera));
      // One hand: in its side's folder where the side decides its labels.
      const std::optional<HandSide> side = CommonSide(s);
      const bool labels_two = k < run.sequences.size() && run.sequences[k].two_hands();
      std::filesystem::path folder = dir;
      if (labels_two && side) {
        folder /= std::string(HandSideName(*side));
        datasets::CreateFolder(folder);
      }
      datasets::WritePredictionText(folder / (s.name + ".txt"), frames);
    }
  }
}

}  // namespace handtrack::eval
