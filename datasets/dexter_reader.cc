#include "datasets/dexter_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <system_error>

#include "datasets/camera_file.h"
#include "datasets/depth_files.h"
#include "datasets/depth_png.h"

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
  const fs::path label_file = seq.dir / "annotations" / "Pos3D.txt";
  std::vector<LabelFrame> raw_labels = ReadPos3D(label_file);
  if (raw_labels.empty()) {
    throw DataError(fmt::format("sequence {}: {} contains no frames", name, label_file.string()));
  }

  if (options.max_frames >= 0) {
    const size_t limit = static_cast<size_t>(options.max_frames);
    if (raw_labels.size() > limit) raw_labels.resize(limit);
    if (seq.depth_files.size() > limit) seq.depth_files.resize(limit);
  }
  if (seq.depth_files.size() != raw_labels.size()) {
    const size_t common = std::min(seq.depth_files.size(), raw_labels.size());
    seq.warnings.push_back(
        fmt::format("sequence {}: {} depth frames but {} label frames; using the first {}", name,
                    seq.depth_files.size(), raw_labels.size(), common));
    seq.depth_files.resize(common);
    raw_labels.resize(common);
  }

  const size_t first = std::min<size_t>(kAxisCheckFrames, seq.depth_files.size());
  for (size_t f = 0; f < first; ++f) seq.first_depth.push_back(ReadSequenceFrame(seq, f));

  seq.axis_check = CheckLabelAxes(seq.first_depth, raw_labels, seq.camera);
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

  seq.labels.reserve(raw_labels.size());
  for (const LabelFrame& frame : raw_labels) {
    seq.labels.push_back(ApplyLabelAxes(seq.axis_check.chosen, frame));
  }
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
