#include "eval/score.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "datasets/prediction_text.h"
#include "datasets/sequence_labels.h"
#include "eval/provenance.h"

namespace handtrack::eval {
namespace fs = std::filesystem;

namespace {

// The dataset's hash as the evaluation computes it; for a flat folder of label files,
// which DatasetHash does not look at (it hashes sequence folders), the label files.
std::string LabelDatasetHash(const fs::path& root, const std::vector<std::string>& names) {
  if (!datasets::IsFlatLabelFolder(root)) return DatasetHash(root);
  std::vector<fs::path> files;
  for (const std::string& n : names) files.push_back(n + ".txt");
  return FilesHash(root, files);
}

std::string DatasetName(const fs::path& dir) {
  std::string name = fs::absolute(dir).lexically_normal().filename().string();
  if (name.empty()) name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  return name;
}

constexpr std::array<HandSide, 2> kSides = {HandSide::kRight, HandSide::kLeft};

fs::path SideFile(const fs::path& pred_dir, HandSide side, const std::string& name) {
  return pred_dir / std::string(HandSideName(side)) / (name + ".txt");
}

// One prediction file's joints: no more lines than the sequence has label frames (fewer:
// a warning naming the frames left unscored).
std::vector<datasets::JointsFrame> ReadJoints(const fs::path& file, const std::string& name,
                                              size_t frames, int min_joints,
                                              std::vector<std::string>& warnings) {
  std::vector<datasets::JointsFrame> joints = datasets::ReadPredictionText(file, min_joints);
  if (joints.size() > frames) {
    throw datasets::DataError(
        fmt::format("{}: line {}: {} prediction lines, but sequence {} has {} label frames (0-{})",
                    file.string(), frames + 1, joints.size(), name, frames, frames - 1));
  }
  if (joints.size() < frames) {
    const std::string unscored = joints.size() + 1 == frames
                                     ? fmt::format("frame {}", frames - 1)
                                     : fmt::format("frames {}-{}", joints.size(), frames - 1);
    warnings.push_back(
        fmt::format("sequence {}: {} has {} prediction lines for {} label frames; {} left unscored",
                    name, file.string(), joints.size(), frames, unscored));
  }
  return joints;
}

// A sequence's predicted frames from its files (score.h's layout).
std::vector<MethodFrame> ReadPredictedFrames(const ScoreOptions& options, const std::string& name,
                                             size_t frames, std::vector<std::string>& warnings) {
  const int min_joints = *std::max_element(options.tips_1based.begin(), options.tips_1based.end());
  auto tips = [&](const datasets::JointsFrame& frame) {
    Fingertips t;
    for (int i = 0; i < 5; ++i)
      t[i] = datasets::ApplyAxes(options.pred_axes, frame[options.tips_1based[i] - 1]);
    return t;
  };
  std::error_code ec;
  const fs::path plain = options.pred_dir / (name + ".txt");
  std::vector<HandSide> sides;
  for (HandSide side : kSides)
    if (fs::is_regular_file(SideFile(options.pred_dir, side, name), ec)) sides.push_back(side);
  const bool has_plain = fs::is_regular_file(plain, ec);
  if (has_plain && !sides.empty()) {
    throw datasets::DataError(fmt::format(
        "sequence {}: predictions both in {} and in {}: give a hand without a side or hands "
        "with sides, not both",
        name, plain.string(), SideFile(options.pred_dir, sides.front(), name).string()));
  }
  std::vector<MethodFrame> out;
  if (has_plain || sides.empty()) {
    if (!has_plain) {
      throw datasets::DataError(
          fmt::format("sequence {}: no predictions: none of {}, {} and {} exists", name,
                      plain.string(), SideFile(options.pred_dir, HandSide::kRight, name).string(),
                      SideFile(options.pred_dir, HandSide::kLeft, name).string()));
    }
    for (const datasets::JointsFrame& frame : ReadJoints(plain, name, frames, min_joints, warnings))
      out.emplace_back().tips_in_camera = tips(frame);
    return out;
  }
  std::vector<std::vector<datasets::JointsFrame>> joints;
  for (HandSide side : sides)
    joints.push_back(
        ReadJoints(SideFile(options.pred_dir, side, name), name, frames, min_joints, warnings));
  if (joints.size() == 2 && joints[0].size() != joints[1].size()) {
    throw datasets::DataError(fmt::format(
        "sequence {}: {} has {} prediction lines but {} has {}: a two-hand method gives both "
        "hands on every frame",
        name, SideFile(options.pred_dir, sides[0], name).string(), joints[0].size(),
        SideFile(options.pred_dir, sides[1], name).string(), joints[1].size()));
  }
  for (size_t f = 0; f < joints[0].size(); ++f) {
    MethodFrame& m = out.emplace_back();
    m.tips_in_camera = tips(joints[0][f]);
    m.side = sides[0];
    if (joints.size() == 2) m.second_hand = SecondHand{tips(joints[1][f]), std::nullopt, false, {}};
  }
  return out;
}

}  // namespace

void ScoreOptions::Check() const {
  for (size_t i = 0; i < tips_1based.size(); ++i) {
    if (tips_1based[i] < 1) {
      throw std::invalid_argument(fmt::format(
          "--tips: joint {} of 5 is {}: joints are numbered from 1", i + 1, tips_1based[i]));
    }
  }
  if (data_dir.empty()) throw std::invalid_argument("--data: no dataset folder given");
  if (pred_dir.empty()) throw std::invalid_argument("--pred: no prediction folder given");
}

std::optional<std::array<int, 5>> ParseTipJoints(const std::string& text) {
  std::array<int, 5> tips{};
  size_t count = 0, start = 0;
  while (start <= text.size()) {
    const size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (count == tips.size() || item.empty() ||
        item.find_first_not_of("0123456789") != std::string::npos || item.size() > 6)
      return std::nullopt;
    tips[count++] = std::stoi(item);
    if (tips[count - 1] < 1) return std::nullopt;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (count != tips.size()) return std::nullopt;
  return tips;
}

EvalRun ScorePredictions(const ScoreOptions& options) {
  options.Check();
  std::error_code ec;
  if (!fs::is_directory(options.pred_dir, ec)) {
    throw datasets::DataError(
        fmt::format("{}: the prediction folder does not exist", options.pred_dir.string()));
  }
  const std::vector<std::string> names = options.sequences.empty()
                                             ? datasets::ListLabelSequences(options.data_dir)
                                             : options.sequences;

  EvalRun run;
  run.dataset = DatasetName(options.data_dir);
  run.dataset_info = DatasetInfo(options.data_dir);
  run.dataset_hash = LabelDatasetHash(options.data_dir, names);
  run.git = GitRevision(options.source_dir);
  run.threads = 1;
  run.predictions = PredictionSource{options.pred_dir, options.tips_1based, options.pred_axes};

  MethodRun method;
  method.name = options.name.empty() ? DatasetName(options.pred_dir) : options.name;
  method.config = {{"predictions", options.pred_dir.generic_string()},
                   {"tips_1based", options.tips_1based},
                   {"pred_axes", datasets::LabelAxesName(options.pred_axes)}};

  datasets::SequenceOptions read;
  read.label_axes = options.label_axes;
  for (const std::string& name : names) {
    datasets::SequenceLabels labels = datasets::ReadSequenceLabels(options.data_dir, name, read);
    const size_t frames = labels.labels.size();
    SequenceRun sr;
    sr.name = name;
    sr.frames = ReadPredictedFrames(options, name, frames, labels.warnings);
    ScoreSequenceRun(labels.hands, labels.labels, labels.hands_overlap_px, sr);
    method.sequences.push_back(std::move(sr));
    SequenceInfo& info = run.sequences.emplace_back();
    info.name = name, info.axis_check = labels.axis_check;
    for (const datasets::HandLabels& hand : labels.hands) info.labelled_sides.push_back(hand.side);
    info.hands_overlap_px = labels.hands_overlap_px;
    info.warnings = std::move(labels.warnings), info.label_frames = static_cast<int>(frames);
  }

  // Prediction files that no sequence of the dataset claims: named, so that a misspelt
  // file name is not silently left out.
  std::vector<std::string> extra;
  for (const std::string& folder : {std::string(), std::string(HandSideName(HandSide::kRight)),
                                    std::string(HandSideName(HandSide::kLeft))}) {
    for (const fs::directory_entry& entry : fs::directory_iterator(options.pred_dir / folder, ec)) {
      if (!entry.is_regular_file(ec) || entry.path().extension() != ".txt") continue;
      const std::string stem = entry.path().stem().string();
      if (std::find(names.begin(), names.end(), stem) == names.end())
        extra.push_back(folder.empty() ? stem : folder + "/" + stem);
    }
  }
  std::sort(extra.begin(), extra.end());
  if (!extra.empty() && options.sequences.empty()) {
    run.warnings.push_back(
        fmt::format("{}: prediction file(s) with no sequence in the dataset, not scored: {}",
                    options.pred_dir.string(), fmt::join(extra, ", ")));
  }
  ScoreMethodRun(method);
  run.methods.push_back(std::move(method));
  return run;
}

}  // namespace handtrack::eval
