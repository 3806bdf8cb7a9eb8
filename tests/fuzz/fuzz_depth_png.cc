// libFuzzer target: the depth image decoder (DecodeDepthPng, depth_png.h) on arbitrary
// bytes, for a 32x24 camera (the seed corpus's size). It must either return an image of
// the camera's size whose values are 0 (no measurement) or 1..32000 mm, or throw
// DataError; anything else (a crash, a sanitizer report, another exception) is a bug.
//
// Each input is decoded twice: as it is, and with every chunk's CRC recomputed, since
// libpng rejects almost every mutation on its CRC and the decoder behind it (libpng, not
// instrumented for coverage, and datasets/png_io.cc) would otherwise hardly be reached.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "datasets/data_error.h"
#include "datasets/depth_png.h"

namespace {

uint32_t Crc32(std::span<const uint8_t> bytes) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  uint32_t c = 0xffffffffu;
  for (const uint8_t b : bytes) c = table[(c ^ b) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

// Rewrites the CRC of every complete chunk after the 8-byte signature.
std::vector<uint8_t> WithValidCrcs(std::span<const uint8_t> input) {
  std::vector<uint8_t> bytes(input.begin(), input.end());
  size_t at = 8;
  while (at + 12 <= bytes.size()) {
    const uint64_t length = (uint64_t{bytes[at]} << 24) | (uint64_t{bytes[at + 1]} << 16) |
                            (uint64_t{bytes[at + 2]} << 8) | uint64_t{bytes[at + 3]};
    if (at + 12 + length > bytes.size()) break;
    const uint32_t crc = Crc32(std::span<const uint8_t>(bytes).subspan(at + 4, 4 + length));
    const size_t crc_at = at + 8 + length;
    for (int k = 0; k < 4; ++k) bytes[crc_at + k] = static_cast<uint8_t>(crc >> (24 - 8 * k));
    at = crc_at + 4;
  }
  return bytes;
}

void Decode(std::span<const uint8_t> bytes) {
  handtrack::CameraIntrinsics camera;
  camera.width = 32;
  camera.height = 24;
  camera.fx = camera.fy = 30;
  camera.cx = 16;
  camera.cy = 12;
  try {
    const handtrack::DepthImage depth = handtrack::datasets::DecodeDepthPng(bytes, camera, "fuzz");
    if (depth.width != camera.width || depth.height != camera.height ||
        depth.depth_mm.size() != static_cast<size_t>(camera.width) * camera.height) {
      std::abort();
    }
    for (const float d : depth.depth_mm) {
      if (!(d == 0.f || (d >= 1.f && d < handtrack::datasets::kNoDepth))) std::abort();
    }
  } catch (const handtrack::datasets::DataError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const uint8_t> input(data, size);
  Decode(input);
  Decode(WithValidCrcs(input));
  return 0;
}
