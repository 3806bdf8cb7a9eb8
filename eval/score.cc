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
  const int min_joints = *std::max_element(options.tips_1based.begin(), options.tips_1based.end());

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
    const fs::path pred_file = options.pred_dir / (name + ".txt");
    if (!fs::is_regular_file(pred_file, ec)) {
      throw datasets::DataError(
          fmt::format("sequence {}: no predictions: {} does not exist", name, pred_file.string()));
    }
    const std::vector<datasets::JointsFrame> joints =
        datasets::ReadPredictionText(pred_file, min_joints);
    const size_t frames = labels.labels.size();
    if (joints.size() > frames) {
      throw datasets::DataError(fmt::format(
          "{}: line {}: {} prediction lines, but sequence {} has {} label frames (0-{})",
          pred_file.string(), frames + 1, joints.size(), name, frames, frames - 1));
    }
    if (joints.size() < frames) {
      const std::string unscored = joints.size() + 1 == frames
                                       ? fmt::format("frame {}", frames - 1)
                                       : fmt::format("frames {}-{}", joints.size(), frames - 1);
      labels.warnings.push_back(
          fmt::format("sequence {}: {} has {} prediction lines for {} label frames; {} left "
                      "unscored",
                      name, pred_file.string(), joints.size(), frames, unscored));
    }

    SequenceRun sr;
    sr.name = name;
    for (const datasets::JointsFrame& frame : joints) {
      MethodFrame mf;
      for (int i = 0; i < 5; ++i)
        mf.tips_in_camera[i] =
            datasets::ApplyAxes(options.pred_axes, frame[options.tips_1based[i] - 1]);
      sr.frames.push_back(mf);
    }
    ScoreSequenceRun(labels.labels, sr);
    method.sequences.push_back(std::move(sr));
    SequenceInfo& info = run.sequences.emplace_back();
    info.name = name, info.axis_check = labels.axis_check;
    info.warnings = std::move(labels.warnings), info.label_frames = static_cast<int>(frames);
  }

  // Prediction files that no sequence of the dataset claims: named, so that a misspelt
  // file name is not silently left out.
  std::vector<std::string> extra;
  for (const fs::directory_entry& entry : fs::directory_iterator(options.pred_dir, ec)) {
    if (!entry.is_regular_file(ec) || entry.path().extension() != ".txt") continue;
    const std::string stem = entry.path().stem().string();
    if (std::find(names.begin(), names.end(), stem) == names.end()) extra.push_back(stem);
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
