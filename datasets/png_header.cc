#include "datasets/png_header.h"

#include <algorithm>
#include <array>

namespace handtrack::datasets {
namespace {

constexpr std::array<uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

uint32_t BigEndian32(std::span<const uint8_t> bytes, size_t at) {
  return (uint32_t{bytes[at]} << 24) | (uint32_t{bytes[at + 1]} << 16) |
         (uint32_t{bytes[at + 2]} << 8) | uint32_t{bytes[at + 3]};
}

}  // namespace

std::variant<PngHeader, std::string> ReadPngHeader(std::span<const uint8_t> bytes) {
  if (bytes.empty()) return std::string("the file is empty");
  if (bytes.size() < kSignature.size() ||
      !std::equal(kSignature.begin(), kSignature.end(), bytes.begin())) {
    return std::string("not a PNG (no PNG signature)");
  }
  // Signature (8), then the IHDR chunk: length (4) = 13, type (4), 13 bytes of data, CRC (4).
  constexpr size_t kHeaderEnd = 8 + 4 + 4 + 13;
  if (bytes.size() < kHeaderEnd) return std::string("truncated PNG header");
  const std::array<uint8_t, 4> ihdr = {'I', 'H', 'D', 'R'};
  if (BigEndian32(bytes, 8) != 13 || !std::equal(ihdr.begin(), ihdr.end(), bytes.begin() + 12)) {
    return std::string("corrupt PNG header (no IHDR chunk first)");
  }
  PngHeader header;
  header.width = BigEndian32(bytes, 16);
  header.height = BigEndian32(bytes, 20);
  header.bit_depth = bytes[24];
  header.colour_type = bytes[25];
  return header;
}

}  // namespace handtrack::datasets
