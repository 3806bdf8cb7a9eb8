// Recordings without labels, for `handtrack track`: either the Dexter 1 layout
//
//   <root>/camera.json              optional (else the Senz3D intrinsics, camera_file.h)
//   <root>/<seq>/tof/depth/*.png    depth frames, sorted by the number in the name
//   <root>/<seq>/tof/mask/*.png     optional hand masks, one per depth frame: depth_N.png's
//                                   is mask_N.png (MaskFileFor); 8-bit grey, the camera's
//                                   size, non-zero = hand. Never given to a method: only
//                                   the scoring after the run reads them.
//   <root>/<seq>/tof/object/*.png   optional object masks, likewise (object_N.png): the held
//                                   object where it is in view, which may hide the hand;
//                                   only with hand masks.
//
// or a plain folder of depth PNGs with its camera, one sequence named after the folder:
//
//   <root>/*.png                    depth frames, sorted by the number in the name
//   <root>/camera.json              required: a folder of PNGs says nothing of its sensor
//
// Label files, when there are any, are not read: the sequences have no labels and no
// axis check. Every function here throws DataError on bad input, naming the folder or the
// file and the problem (the depth files' own errors are those of dexter_reader.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/dexter_reader.h"

namespace handtrack::datasets {

enum class RecordingLayout { kDexter, kPlainFolder };

struct Recording {
  std::filesystem::path root;
  RecordingLayout layout = RecordingLayout::kDexter;
  std::vector<std::string> sequences;  // sorted by name; a plain folder: the folder's name
};

// The layout of root and its sequences. Sequence folders win over PNGs in root itself.
// Throws when root does not exist, is not a folder, holds neither layout, or is a plain
// folder without camera.json.
Recording FindRecording(const std::filesystem::path& root);

// The depth frames of sequence `name` of the recording: labels empty, axis_check left at
// its default, first_depth the first frame only (decoded now, so that a broken recording
// stops before the run). options.max_frames applies; options.label_axes is ignored.
// With a tof/mask folder, mask_files holds the mask of every depth frame (a missing one
// throws, naming the file) and the first is decoded now, so a wrong size stops the run;
// likewise object_mask_files with a tof/object folder (which needs a tof/mask one).
Sequence ReadDepthSequence(const Recording& recording, const std::string& name,
                           const SequenceOptions& options = {});

// The mask file of a depth frame in the folder `kind` beside depth/:
// <seq>/tof/depth/depth_N.png -> <seq>/tof/<kind>/<kind>_N.png (a name not starting with
// "depth" keeps its name). kHandMasks or kObjectMasks.
inline constexpr std::string_view kHandMasks = "mask";
inline constexpr std::string_view kObjectMasks = "object";
std::filesystem::path MaskFileFor(const std::filesystem::path& depth_file,
                                  std::string_view kind = kHandMasks);

// The hand mask of frame f (< mask_files.size()), row-major, 1 = hand. Throws DataError
// naming the file when it is not an 8-bit grey PNG of the camera's size.
std::vector<uint8_t> ReadSequenceMask(const Sequence& seq, size_t f);
// The same of the object mask (f < object_mask_files.size()), 1 = object.
std::vector<uint8_t> ReadSequenceObjectMask(const Sequence& seq, size_t f);

}  // namespace handtrack::datasets
