// A dataset's labels alone, for scoring predictions (`handtrack score`): no depth is
// needed. Two layouts are read:
//
//   <root>/<seq>/annotations/Pos3D.txt   the Dexter 1 layout (dexter_reader.h), with or
//                                        without <root>/<seq>/tof/depth/; or its side
//                                        folders (annotations/left/, right/), of which
//                                        the single-hand labels are read (Sequence::labels)
//   <root>/<seq>.txt                     a flat folder of Pos3D files, such as the vendored
//                                        Dexter 1 labels (datasets/dexter1_annotations/)
//
// With depth the sequence is read as the evaluation reads it (ReadSequence: the labels'
// axes checked against the depth, the labels cut to the depth's frame count), so that
// scoring a method's written predictions gives the evaluation's numbers. Without depth
// the axes cannot be checked: they are the override (SequenceOptions::label_axes) or
// as-is, and AxisCheck::without_depth says so.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "datasets/data_error.h"
#include "datasets/dexter_reader.h"
#include "datasets/hand_labels.h"

namespace handtrack::datasets {

struct SequenceLabels {
  std::string name;
  std::filesystem::path label_file;
  std::vector<LabelFrame> labels;  // in the canonical axes (axis_check.chosen applied)
  // Every labelled hand, right before left (of a flat label file: one right hand), the
  // same axes; `labels` is hands[kPrimaryHand]'s.
  std::vector<HandLabels> hands;
  std::vector<int> hands_overlap_px;  // annotations/hands_overlap.txt; empty when absent
  AxisCheck axis_check;
  std::vector<std::string> warnings;
};

// The sequences of a dataset that has labels, sorted: the folders with
// annotations/Pos3D.txt (or annotations/left/ or right/ Pos3D.txt); when there is none, the
// <seq>.txt files of a flat folder. Throws DataError when root is missing or holds neither.
std::vector<std::string> ListLabelSequences(const std::filesystem::path& root);

// Whether `root` is a flat folder of label files (no sequence folder with labels).
bool IsFlatLabelFolder(const std::filesystem::path& root);

// The labels of sequence `name` (options.max_frames applies). Throws DataError naming the
// file and the problem, or the two places looked at when there are no labels.
SequenceLabels ReadSequenceLabels(const std::filesystem::path& root, const std::string& name,
                                  const SequenceOptions& options = {});

}  // namespace handtrack::datasets
