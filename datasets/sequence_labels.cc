#include "datasets/sequence_labels.h"

#include <fmt/format.h>

#include <algorithm>
#include <system_error>

#include "datasets/hand_labels.h"
#include "datasets/hands_overlap_text.h"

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
    result.hands = std::move(seq.hands);
    result.hands_overlap_px = std::move(seq.hands_overlap_px);
    result.axis_check = seq.axis_check;
    result.warnings = std::move(seq.warnings);
    return result;
  }

  std::vector<HandLabelFile> files = FindHandLabelFiles(root / name, name);
  if (!fs::is_regular_file(files[kPrimaryHand].file, ec)) {
    const fs::path flat = FlatLabelFile(root, name);
    if (!fs::is_regular_file(flat, ec)) {
      throw DataError(fmt::format("sequence {}: no labels: neither {} nor {} exists", name,
                                  files[kPrimaryHand].file.string(), flat.string()));
    }
    files = {{HandSide::kRight, flat, false}};
  }
  result.label_file = files[kPrimaryHand].file;
  result.axis_check.without_depth = true;
  result.axis_check.overridden = options.label_axes.has_value();
  result.axis_check.chosen = options.label_axes.value_or(LabelAxes::kAsIs);
  for (const HandLabelFile& file : files) {
    std::vector<LabelFrame> raw = ReadPos3D(file.file);
    if (raw.empty())
      throw DataError(fmt::format("sequence {}: {} contains no frames", name, file.file.string()));
    if (options.max_frames >= 0 && raw.size() > static_cast<size_t>(options.max_frames))
      raw.resize(options.max_frames);
    HandLabels& hand = result.hands.emplace_back(HandLabels{file.side, file.file, {}});
    hand.frames.reserve(raw.size());
    for (const LabelFrame& frame : raw)
      hand.frames.push_back(ApplyLabelAxes(result.axis_check.chosen, frame));
  }
  result.labels = result.hands[kPrimaryHand].frames;
  const fs::path overlap_file = root / name / "annotations" / "hands_overlap.txt";
  if (fs::is_regular_file(overlap_file, ec)) {
    result.hands_overlap_px = ReadHandsOverlap(overlap_file);
    if (options.max_frames >= 0 &&
        result.hands_overlap_px.size() > static_cast<size_t>(options.max_frames))
      result.hands_overlap_px.resize(options.max_frames);
  }
  return result;
}

}  // namespace handtrack::datasets
