#include "datasets/depth_sequence.h"

#include <fmt/format.h>

#include <system_error>

#include "datasets/camera_file.h"
#include "datasets/depth_files.h"
#include "datasets/real_frames.h"

namespace handtrack::datasets {
namespace fs = std::filesystem;

namespace {

// "data/rec/" and "data/rec" both name the sequence "rec".
std::string FolderName(const fs::path& dir) {
  const fs::path p = fs::absolute(dir).lexically_normal();
  const std::string name = p.filename().string();
  return name.empty() ? p.parent_path().filename().string() : name;
}

// The masks of `kind` (MaskFileFor) of every depth frame when the folder <seq>/tof/<kind>
// exists, else none; a missing one throws, naming it.
std::vector<fs::path> ListMaskFiles(const Sequence& seq, const fs::path& depth_dir,
                                    std::string_view kind) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(depth_dir.parent_path() / kind, ec)) return files;
  for (const fs::path& depth_file : seq.depth_files) {
    fs::path file = MaskFileFor(depth_file, kind);
    if (!fs::is_regular_file(file, ec)) {
      throw DataError(fmt::format("sequence {}: {} has no {} mask: {} does not exist", seq.name,
                                  depth_file.filename().string(),
                                  kind == kHandMasks ? "hand" : kind, file.string()));
    }
    files.push_back(std::move(file));
  }
  return files;
}

}  // namespace

Recording FindRecording(const fs::path& root) {
  Recording recording;
  recording.root = root;
  recording.sequences = ListSequences(root);  // throws when root is missing or not a folder
  if (!recording.sequences.empty()) return recording;
  if (!HasDepthPngs(root)) {
    throw DataError(fmt::format(
        "{}: no depth frames: neither sequence folders (<seq>/tof/depth/*.png) nor depth PNGs "
        "in the folder itself",
        root.string()));
  }
  std::error_code ec;
  if (!fs::is_regular_file(root / "camera.json", ec)) {
    throw DataError(fmt::format(
        "{}: a plain folder of depth PNGs needs a camera.json beside them (fx, fy, cx, cy, "
        "width, height)",
        root.string()));
  }
  recording.layout = RecordingLayout::kPlainFolder;
  recording.sequences = {FolderName(root)};
  return recording;
}

Sequence ReadDepthSequence(const Recording& recording, const std::string& name,
                           const SequenceOptions& options) {
  Sequence seq;
  seq.name = name;
  const CameraFile camera_file = ReadDatasetCameraFile(recording.root);
  seq.camera = camera_file.camera;
  seq.depth_format = camera_file.depth;
  fs::path depth_dir;
  if (recording.layout == RecordingLayout::kPlainFolder) {
    if (name != recording.sequences.front()) {
      throw DataError(
          fmt::format("sequence {}: {} is a plain folder of depth frames, its one sequence is {}",
                      name, recording.root.string(), recording.sequences.front()));
    }
    seq.dir = depth_dir = recording.root;
  } else {
    seq.dir = recording.root / name;
    std::error_code ec;
    if (!fs::is_directory(seq.dir, ec)) {
      throw DataError(fmt::format("sequence {}: folder {} does not exist", name, seq.dir.string()));
    }
    depth_dir = seq.dir / "tof" / "depth";
  }
  seq.depth_files = ListDepthFiles(depth_dir, name, seq.warnings);
  if (options.max_frames >= 0 && seq.depth_files.size() > static_cast<size_t>(options.max_frames))
    seq.depth_files.resize(options.max_frames);
  if (!seq.depth_files.empty()) seq.first_depth.push_back(ReadSequenceFrame(seq, 0));
  if (recording.layout == RecordingLayout::kDexter) {
    seq.mask_files = ListMaskFiles(seq, depth_dir, kHandMasks);
    if (!seq.mask_files.empty()) ReadSequenceMask(seq, 0);
    seq.object_mask_files = ListMaskFiles(seq, depth_dir, kObjectMasks);
    if (!seq.object_mask_files.empty()) {
      if (seq.mask_files.empty()) {
        throw DataError(fmt::format("sequence {}: {} has object masks but no hand masks ({})", name,
                                    seq.dir.string(), (depth_dir.parent_path() / "mask").string()));
      }
      ReadSequenceObjectMask(seq, 0);
    }
  }
  return seq;
}

fs::path MaskFileFor(const fs::path& depth_file, std::string_view kind) {
  std::string name = depth_file.filename().string();
  if (name.starts_with("depth")) name.replace(0, 5, kind);
  return depth_file.parent_path().parent_path() / kind / name;
}

std::vector<uint8_t> ReadSequenceMask(const Sequence& seq, size_t f) {
  return ReadMaskPng(seq.mask_files.at(f), seq.camera);
}

std::vector<uint8_t> ReadSequenceObjectMask(const Sequence& seq, size_t f) {
  return ReadMaskPng(seq.object_mask_files.at(f), seq.camera);
}

}  // namespace handtrack::datasets
