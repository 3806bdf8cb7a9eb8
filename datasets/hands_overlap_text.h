// annotations/hands_overlap.txt of a two-hand sequence (the layout: dexter_reader.h): one
// line per frame, the number of pixels where the two hands overlap in the image (a
// non-negative integer; how the synthetic benchmark counts them: synth/hands_overlap.h).
// 0 means the hands are apart. Bad input throws DataError naming the file, the line
// (1-based) and the text.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/data_error.h"

namespace handtrack::datasets {

std::vector<int> ReadHandsOverlap(const std::filesystem::path& file);
// The same on text in memory; `source_name` names the text in messages.
std::vector<int> ParseHandsOverlap(std::string_view text, const std::string& source_name);
// Written atomically (file_io.h).
void WriteHandsOverlap(const std::filesystem::path& file, const std::vector<int>& overlap_px);

}  // namespace handtrack::datasets
