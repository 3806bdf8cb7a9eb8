#include "datasets/sequence_labels.h"

#include <fmt/format.h>

#include <algorithm>
#include <system_error>

#include "datasets/hand_labels.h"

namespace handtrack::datasets {
namespace fs = std::filesystem;

namespace {

fs::path FlatLabelFile(const fs::path& root, const std::string& name) {
  return root / (name + ".txt");
}

std::vector<std::string> LayoutSequences(const fs::path& root) {
  std::error_code ec;
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(root, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory(ec) && HasHandLabelFiles(root / name)) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

void CheckRoot(const fs::path& root) {
  std::error_code ec;
  if (!fs::exists(root, ec))
    throw DataError(fmt::format("dataset root {} does not exist", root.string()));
  if (!fs::is_directory(root, ec))
    throw DataError(fmt::format("dataset root {} is not a directory", root.string()));
}

}  // namespace

bool IsFlatLabelFolder(const fs::path& root) {
  CheckRoot(root);
  return LayoutSequences(root).empty();
}

std::vector<std::string> ListLabelSequences(const fs::path& root) {
  CheckRoot(root);
  std::vector<std::string> names = LayoutSequences(root);
  if (!names.empty()) return names;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(root, ec)) {
    if (entry.is_regular_file(ec) && entry.path().extension() == ".txt")
      names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  if (names.empty()) {
    throw DataError(
        fmt::format("{}: no labels found (neither <seq>/annotations/Pos3D.txt nor <seq>.txt files)",
                    root.string()));
  }
  return names;
}

SequenceLabels ReadSequenceLabels(const fs::path& root, const std::string& name,
                                  const SequenceOptions& options) {
  CheckRoot(root);
  std::error_code ec;
  SequenceLabels result;
  result.name = name;
  if (fs::is_directory(root / name / "tof" / "depth", ec)) {
    Sequence seq = ReadSequence(root, name, options);
    result.label_file = seq.hands[kPrimaryHand].file;
    result.labels = std::move(seq.labels);
    result.axis_check = seq.axis_check;
    result.warnings = std::move(seq.warnings);
    return result;
  }

  result.label_file = FindHandLabelFiles(root / name, name)[kPrimaryHand].file;
  if (!fs::is_regular_file(result.label_file, ec)) {
    const fs::path flat = FlatLabelFile(root, name);
    if (!fs::is_regular_file(flat, ec)) {
      throw DataError(fmt::format("sequence {}: no labels: neither {} nor {} exists", name,
                                  result.label_file.string(), flat.string()));
    }
    result.label_file = flat;
  }
  std::vector<LabelFrame> raw = ReadPos3D(result.label_file);
  if (raw.empty()) {
    throw DataError(
        fmt::format("sequence {}: {} contains no frames", name, result.label_file.string()));
  }
  if (options.max_frames >= 0 && raw.size() > static_cast<size_t>(options.max_frames))
    raw.resize(options.max_frames);
  result.axis_check.without_depth = true;
  result.axis_check.overridden = options.label_axes.has_value();
  result.axis_check.chosen = options.label_axes.value_or(LabelAxes::kAsIs);
  result.labels.reserve(raw.size());
  for (const LabelFrame& frame : raw)
    result.labels.push_back(ApplyLabelAxes(result.axis_check.chosen, frame));
  return result;
}

}  // namespace handtrack::datasets
