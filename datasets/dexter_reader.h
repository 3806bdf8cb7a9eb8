// Reader for the Dexter 1 layout (Sridhar, Oulasvirta, Theobalt, ICCV 2013), which the
// synthetic benchmark also writes:
//
//   <root>/camera.json                      optional, see camera_file.h
//   <root>/<seq>/tof/depth/*.png            16-bit z-depth in mm, sorted by the number in the name
//   <root>/<seq>/annotations/Pos3D.txt      per frame 6 lines "x, y, z" (mm), then a blank line
//   <root>/<seq>/annotations/Pos2D.txt      optional, per frame 6 lines "u, v"
//
// That is one hand, a right one (Dexter 1's). This project extends the layout to left
// hands and to two hands: the same files in a folder per side (hand_labels.h),
//
//   <root>/<seq>/annotations/left/Pos3D.txt     (and Pos2D.txt) a left hand
//   <root>/<seq>/annotations/right/Pos3D.txt    (and Pos2D.txt) a right hand
//   <root>/<seq>/annotations/hands_overlap.txt  optional, two hands: per frame the number
//                                               of pixels where they overlap in the image
//                                               (hands_overlap_text.h)
//
// A sequence with only left/ is a left hand, with left/ and right/ a two-hand one. Labels
// both in annotations/ itself and in a side folder are an error. Every hand's labels
// follow the rules of the single hand's: a count that differs from the depth's is a
// warning and the frames all of them have are kept; one axis convention, checked on the
// points of all of them.
//
// Label point order: thumb, index, middle, ring, little fingertip, palm centre.
// A coordinate of 3.2001e7 marks a marker that was not annotated: kept as invalid.
// Depth of 0 or >= 32001 (mm) is no measurement and becomes 0 in the DepthImage
// (depth_format.h: other encodings and units).
//
// Every function here throws DataError on bad input, with a message naming the file,
// the frame (or line) and the problem.
//
// The parts: label_text.h reads and writes the label files, camera_file.h camera.json,
// depth_png.h the depth PNGs and label_axes.h decides the labels' axis convention; this
// file puts them together into sequences.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "datasets/data_error.h"
#include "datasets/depth_format.h"
#include "datasets/hand_labels.h"
#include "datasets/label_axes.h"
#include "datasets/label_text.h"
#include "tracker/depth_image.h"

namespace handtrack::datasets {

struct SequenceOptions {
  std::optional<LabelAxes> label_axes;  // skips the axis check's choice when set
  int max_frames = -1;                  // read only the first frames; -1 = all
};

struct Sequence {
  std::string name;
  std::filesystem::path dir;
  CameraIntrinsics camera;
  DepthFormat depth_format;                        // from camera.json
  std::vector<std::filesystem::path> depth_files;  // same length as every hand's labels
  // The first frames (at most kAxisCheckFrames), decoded for the axis check and kept so
  // that ReadSequenceFrame need not decode them again. The others are decoded on demand:
  // a whole sequence in memory would be 300 KB a frame.
  std::vector<DepthImage> first_depth;
  // Hand masks, one per depth file, or none (depth_sequence.h; the Dexter 1 reader reads none).
  std::vector<std::filesystem::path> mask_files;
  // Object masks likewise (the held object in view), or none; only with hand masks.
  std::vector<std::filesystem::path> object_mask_files;
  // Every labelled hand, right before left (hand_labels.h), in the canonical axes.
  std::vector<HandLabels> hands;
  // The single-hand labels that eval and score use: the only hand's, or of a two-hand
  // sequence the right hand's (a copy of that entry of `hands`); in the canonical axes.
  std::vector<LabelFrame> labels;
  // annotations/hands_overlap.txt, one count per frame; empty when there is none.
  std::vector<int> hands_overlap_px;
  AxisCheck axis_check;
  std::vector<std::string> warnings;  // e.g. depth/label count mismatch
};

// Sequence folders under root: sub-folders that contain tof/depth, sorted by name.
std::vector<std::string> ListSequences(const std::filesystem::path& root);

// Reads <root>/<name>: checks every depth file's name and decodes the first frames
// (first_depth), throwing on the first of them that is bad; the other frames are read by
// ReadSequenceFrame. Warnings (not errors): the depth and label counts differ, for any
// hand, or the depth's and hands_overlap.txt's (the common prefix is kept, both counts
// named, and a side folder's file); a gap in the frames' numbering (frames are taken in
// order); no label convention agrees with the depth.
Sequence ReadSequence(const std::filesystem::path& root, const std::string& name,
                      const SequenceOptions& options = {});

// Frame f (< depth_files.size()) of a sequence that ReadSequence read. Throws DataError
// naming the sequence, the frame and the file when the PNG is bad.
DepthImage ReadSequenceFrame(const Sequence& seq, size_t f);

}  // namespace handtrack::datasets
