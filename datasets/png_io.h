// PNG images through libpng: decoded from memory, with every problem a DataError naming
// the image, and written as 8- or 16-bit grey or RGB. (OpenCV's imgcodecs did this before:
// it brings in some 120 more shared libraries, which took 0.1 s at every start of every
// program and test.)
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace handtrack::datasets {

struct PngImage {
  int width = 0, height = 0;
  // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA; palette images are expanded to RGB and grey
  // below 8 bits to 8 bits. A tRNS chunk is ignored.
  int channels = 0;
  int bit_depth = 0;              // 8 or 16
  std::vector<uint16_t> samples;  // row-major, `channels` per pixel, in R, G, B(, A) order
  std::string Describe() const;   // e.g. "16-bit unsigned with 3 channels"
};

// Throws DataError "<source_name>: cannot decode image: <why>" on anything libpng rejects
// (a bad signature, a CRC error in a critical chunk, truncated or corrupt data, no IEND),
// and on images of more than 2^26 pixels.
PngImage DecodePng(std::span<const uint8_t> bytes, const std::string& source_name);

// Writes width x height pixels of `channels` (1 grey or 3 RGB) `bit_depth`-bit (8 or 16)
// samples, row-major in R, G, B order, with OpenCV's imwrite defaults, which the committed
// data was written with: the Sub filter, zlib level 1 and its run-length strategy. Throws
// DataError naming the file.
void WritePng(const std::filesystem::path& file, int width, int height, int channels, int bit_depth,
              std::span<const uint16_t> samples);

// The same for 8-bit pixels in B, G, R order (OpenCV's), rows `stride` bytes apart.
void WriteBgrPng(const std::filesystem::path& file, int width, int height, const uint8_t* bgr,
                 size_t stride);

}  // namespace handtrack::datasets
