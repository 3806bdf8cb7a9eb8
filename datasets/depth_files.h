// The depth PNGs of one sequence folder, in frame order: what the Dexter 1 reader
// (dexter_reader.h) and the reader of recordings without labels (depth_sequence.h) share.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace handtrack::datasets {

// The *.png files of depth_dir sorted by the last number in their names (depth_10.png ->
// 10). Throws DataError naming `sequence` and the folder when it does not exist, holds no
// PNG, a PNG has no number in its name or two share one. A gap in the numbering is only a
// warning (appended to `warnings`): the frames are then taken in sorted order, which is
// what the labels follow.
std::vector<std::filesystem::path> ListDepthFiles(const std::filesystem::path& depth_dir,
                                                  const std::string& sequence,
                                                  std::vector<std::string>& warnings);

// Whether dir directly holds at least one *.png (any case): a plain folder of depth frames.
bool HasDepthPngs(const std::filesystem::path& dir);

}  // namespace handtrack::datasets
