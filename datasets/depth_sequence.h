// Recordings without labels, for `handtrack track`: either the Dexter 1 layout
//
//   <root>/camera.json              optional (else the Senz3D intrinsics, camera_file.h)
//   <root>/<seq>/tof/depth/*.png    depth frames, sorted by the number in the name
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

#include <filesystem>
#include <string>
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
Sequence ReadDepthSequence(const Recording& recording, const std::string& name,
                           const SequenceOptions& options = {});

}  // namespace handtrack::datasets
