#include "datasets/hand_labels.h"

#include <fmt/format.h>

#include <system_error>

namespace handtrack::datasets {
namespace fs = std::filesystem;

namespace {

fs::path SingleHandFile(const fs::path& seq_dir) { return seq_dir / "annotations" / "Pos3D.txt"; }

fs::path SideFile(const fs::path& seq_dir, HandSide side) {
  return seq_dir / "annotations" / std::string(HandSideName(side)) / "Pos3D.txt";
}

}  // namespace

std::vector<HandLabelFile> FindHandLabelFiles(const fs::path& seq_dir, const std::string& name) {
  std::error_code ec;
  std::vector<HandLabelFile> files;
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    if (fs::exists(SideFile(seq_dir, side), ec))
      files.push_back({side, SideFile(seq_dir, side), true});
  }
  const fs::path single = SingleHandFile(seq_dir);
  if (files.empty()) return {{HandSide::kRight, single, false}};
  if (fs::exists(single, ec)) {
    throw DataError(fmt::format(
        "sequence {}: both {} and {} exist: the labels are either annotations/Pos3D.txt (one "
        "right hand) or annotations/left/ and annotations/right/, not both",
        name, single.string(), files[0].file.string()));
  }
  return files;
}

bool HasHandLabelFiles(const fs::path& seq_dir) {
  std::error_code ec;
  return fs::exists(SingleHandFile(seq_dir), ec) ||
         fs::exists(SideFile(seq_dir, HandSide::kRight), ec) ||
         fs::exists(SideFile(seq_dir, HandSide::kLeft), ec);
}

}  // namespace handtrack::datasets
