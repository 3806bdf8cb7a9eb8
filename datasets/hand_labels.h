// Which hands a sequence folder labels, and where (the layout: dexter_reader.h):
//
//   annotations/Pos3D.txt         one hand, a right one (Dexter 1's own layout)
//   annotations/left/Pos3D.txt    a left hand
//   annotations/right/Pos3D.txt   a right hand (with left/: a two-hand sequence)
//
// A sequence uses either the first form or the side folders, never both.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "datasets/data_error.h"
#include "datasets/label_text.h"
#include "tracker/hand_side.h"

namespace handtrack::datasets {

struct HandLabelFile {
  HandSide side = HandSide::kRight;
  std::filesystem::path file;   // the Pos3D.txt
  bool in_side_folder = false;  // annotations/<side>/, not Dexter 1's annotations/ itself
};

// One hand's labels of a sequence.
struct HandLabels {
  HandSide side = HandSide::kRight;
  std::filesystem::path file;      // the Pos3D.txt they were read from
  std::vector<LabelFrame> frames;  // in the canonical axes (once the reader has chosen them)
};

// The label files of the sequence folder `seq_dir` (sequence `name` in messages): the side
// folders that hold a Pos3D.txt, right before left, or else annotations/Pos3D.txt as a
// right hand (listed even when it does not exist: reading it reports that). Throws
// DataError naming both files when annotations/Pos3D.txt and a side folder's are both
// present.
std::vector<HandLabelFile> FindHandLabelFiles(const std::filesystem::path& seq_dir,
                                              const std::string& name);

// Whether the folder holds any label file of the layout.
bool HasHandLabelFiles(const std::filesystem::path& seq_dir);

// Which of the files holds a sequence's single-hand labels (Sequence::labels): its only
// hand's, or of two hands the right one's (the first).
inline constexpr size_t kPrimaryHand = 0;

}  // namespace handtrack::datasets
