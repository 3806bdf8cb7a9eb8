#include "datasets/dexter_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <system_error>

#include "datasets/camera_file.h"
#include "datasets/depth_files.h"
#include "datasets/depth_png.h"
#include "datasets/hands_overlap_text.h"

// Frame indices in messages are 0-based (the index into the returned vectors).

namespace handtrack::datasets {
namespace fs = std::filesystem;

std::vector<std::string> ListSequences(const fs::path& root) {
  std::error_code ec;
  if (!fs::exists(root, ec)) {
    throw DataError(fmt::format("dataset root {} does not exist", root.string()));
  }
  if (!fs::is_directory(root, ec)) {
    throw DataError(fmt::format("dataset root {} is not a directory", root.string()));
  }
  fs::directory_iterator it(root, ec);
  if (ec)
    throw DataError(fmt::format("cannot list dataset root {}: {}", root.string(), ec.message()));
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : it) {
    if (entry.is_directory(ec) && fs::is_directory(entry.path() / "tof" / "depth", ec)) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

Sequence ReadSequence(const fs::path& root, const std::string& name,
                      const SequenceOptions& options) {
  Sequence seq;
  seq.name = name;
  seq.dir = root / name;
  const CameraFile camera_file = ReadDatasetCameraFile(root);  // also checks that root exists
  seq.camera = camera_file.camera;
  seq.depth_format = camera_file.depth;
  std::error_code ec;
  if (!fs::is_directory(seq.dir, ec)) {
    throw DataError(fmt::format("sequence {}: folder {} does not exist", name, seq.dir.string()));
  }

  // The depth first: an empty sequence folder is reported as such, not as missing labels.
  seq.depth_files = ListDepthFiles(seq.dir / "tof" / "depth", name, seq.warnings);
  const std::vector<HandLabelFile> label_files = FindHandLabelFiles(seq.dir, name);
  std::vector<std::vector<LabelFrame>> raw_labels;
  for (const HandLabelFile& file : label_files) {
    raw_labels.push_back(ReadPos3D(file.file));
    if (raw_labels.back().empty()) {
      throw DataError(fmt::format("sequence {}: {} contains no frames", name, file.file.string()));
    }
  }
  const fs::path overlap_file = seq.dir / "annotations" / "hands_overlap.txt";
  const bool has_overlap = fs::exists(overlap_file, ec);
  if (has_overlap) seq.hands_overlap_px = ReadHandsOverlap(overlap_file);

  if (options.max_frames >= 0) {
    const size_t limit = static_cast<size_t>(options.max_frames);
    for (std::vector<LabelFrame>& labels : raw_labels) {
      if (labels.size() > limit) labels.resize(limit);
    }
    if (seq.depth_files.size() > limit) seq.depth_files.resize(limit);
    if (seq.hands_overlap_px.size() > limit) seq.hands_overlap_px.resize(limit);
  }
  size_t common = seq.depth_files.size();
  for (const std::vector<LabelFrame>& labels : raw_labels) common = std::min(common, labels.size());
  if (has_overlap) common = std::min(common, seq.hands_overlap_px.size());
  for (size_t h = 0; h < raw_labels.size(); ++h) {
    if (raw_labels[h].size() == seq.depth_files.size()) continue;
    // Dexter 1's own layout keeps its message; a side folder's names its file.
    seq.warnings.push_back(fmt::format(
        "sequence {}: {} depth frames but {} label frames{}; using the first {}", name,
        seq.depth_files.size(), raw_labels[h].size(),
        label_files[h].in_side_folder ? " in " + label_files[h].file.string() : "", common));
  }
  if (has_overlap && seq.hands_overlap_px.size() != seq.depth_files.size()) {
    seq.warnings.push_back(fmt::format(
        "sequence {}: {} depth frames but {} lines in {}; using the first {}", name,
        seq.depth_files.size(), seq.hands_overlap_px.size(), overlap_file.string(), common));
  }
  seq.depth_files.resize(common);
  for (std::vector<LabelFrame>& labels : raw_labels) labels.resize(common);
  if (has_overlap) seq.hands_overlap_px.resize(common);

  const size_t first = std::min<size_t>(kAxisCheckFrames, seq.depth_files.size());
  for (size_t f = 0; f < first; ++f) seq.first_depth.push_back(ReadSequenceFrame(seq, f));

  std::vector<const std::vector<LabelFrame>*> all_labels;
  for (const std::vector<LabelFrame>& labels : raw_labels) all_labels.push_back(&labels);
  seq.axis_check = CheckLabelAxesOfHands(seq.first_depth, all_labels, seq.camera);
  if (options.label_axes) {
    // The caller knows better; the fractions stay for reporting.
    seq.axis_check.overridden = true;
    seq.axis_check.chosen = *options.label_axes;
    seq.axis_check.agrees =
        seq.axis_check.points_tested > 0 &&
        seq.axis_check.agree_fraction[static_cast<int>(*options.label_axes)] >= 0.5;
  } else if (!seq.axis_check.agrees) {
    const auto& fr = seq.axis_check.agree_fraction;
    if (seq.axis_check.points_tested == 0) {
      seq.warnings.push_back(fmt::format(
          "sequence {}: no valid label points to check the label axes; using as-is", name));
    } else {
      seq.warnings.push_back(fmt::format(
          "sequence {}: no label axis convention agrees with the depth ({} points tested; "
          "as-is {:.2f}, neg-x {:.2f}, neg-y {:.2f}, neg-xy {:.2f}); using {}",
          name, seq.axis_check.points_tested, fr[0], fr[1], fr[2], fr[3],
          LabelAxesName(seq.axis_check.chosen)));
    }
  }

  for (size_t h = 0; h < raw_labels.size(); ++h) {
    HandLabels hand{label_files[h].side, label_files[h].file, {}};
    hand.frames.reserve(raw_labels[h].size());
    for (const LabelFrame& frame : raw_labels[h]) {
      hand.frames.push_back(ApplyLabelAxes(seq.axis_check.chosen, frame));
    }
    seq.hands.push_back(std::move(hand));
  }
  seq.labels = seq.hands[kPrimaryHand].frames;
  return seq;
}

DepthImage ReadSequenceFrame(const Sequence& seq, size_t f) {
  if (f < seq.first_depth.size()) return seq.first_depth[f];
  if (f >= seq.depth_files.size()) {
    throw std::out_of_range(
        fmt::format("sequence {}: frame {} of {}", seq.name, f, seq.depth_files.size()));
  }
  try {
    return ReadDepthPng(seq.depth_files[f], seq.camera, seq.depth_format);
  } catch (const DataError& e) {
    throw DataError(fmt::format("sequence {} frame {}: {}", seq.name, f, e.what()));
  }
}

}  // namespace handtrack::datasets
