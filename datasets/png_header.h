// The image size and pixel format of a PNG, read from its signature and IHDR chunk
// without decoding (PNG specification, sections 5.2 and 11.2.2). The depth reader checks
// the size against the camera before it decodes, so that a file claiming a huge size is
// rejected without allocating it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <variant>

namespace handtrack::datasets {

struct PngHeader {
  uint32_t width = 0;
  uint32_t height = 0;
  int bit_depth = 0;    // 1, 2, 4, 8 or 16
  int colour_type = 0;  // 0 grey, 2 RGB, 3 palette, 4 grey + alpha, 6 RGBA
};

// The header, or a description of why the bytes do not start like a PNG.
std::variant<PngHeader, std::string> ReadPngHeader(std::span<const uint8_t> bytes);

}  // namespace handtrack::datasets
