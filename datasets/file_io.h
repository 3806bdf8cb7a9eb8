// Whole files in, checked files out: the file access that the label, camera and depth
// readers and writers share. Every function throws DataError naming the file.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "datasets/data_error.h"

namespace handtrack::datasets {

// The bytes of a file; DataError naming it when it is missing, not a regular file or
// cannot be read.
std::string ReadWholeFile(const std::filesystem::path& file);

// Opens `file` for writing and throws when that is impossible.
std::ofstream OpenForWriting(const std::filesystem::path& file);

// Closes what OpenForWriting opened; throws when anything written did not reach the file.
void FinishWriting(std::ofstream& out, const std::filesystem::path& file);

}  // namespace handtrack::datasets
