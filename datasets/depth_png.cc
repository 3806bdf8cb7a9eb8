#include "datasets/depth_png.h"

#include <fmt/format.h>

#include <variant>

#include "datasets/file_io.h"
#include "datasets/png_header.h"
#include "datasets/png_io.h"

namespace handtrack::datasets {
namespace fs = std::filesystem;

DepthImage DecodeDepthPng(std::span<const uint8_t> bytes, const CameraIntrinsics& camera,
                          const std::string& source_name, const DepthFormat& format) {
  const auto header = ReadPngHeader(bytes);
  if (const std::string* problem = std::get_if<std::string>(&header)) {
    throw DataError(fmt::format("{}: cannot decode image: {}", source_name, *problem));
  }
  const PngHeader& png = std::get<PngHeader>(header);
  if (png.width != static_cast<uint32_t>(camera.width) ||
      png.height != static_cast<uint32_t>(camera.height)) {
    throw DataError(fmt::format("{}: image is {}x{} but the camera is {}x{}", source_name,
                                png.width, png.height, camera.width, camera.height));
  }
  const PngImage image = DecodePng(bytes, source_name);
  const bool nyu = format.encoding == DepthEncoding::kNyuRgb;
  if (!nyu && (image.bit_depth != 16 || image.channels != 1)) {
    throw DataError(fmt::format("{}: expected 16-bit single-channel depth, got {}", source_name,
                                image.Describe()));
  }
  if (nyu && (image.bit_depth != 8 || image.channels != 3)) {
    throw DataError(
        fmt::format("{}: depth encoding nyu_rgb expects an 8-bit 3-channel image, got {}",
                    source_name, image.Describe()));
  }
  DepthImage depth(image.width, image.height);
  const size_t n = static_cast<size_t>(image.width) * image.height;
  if (nyu) {
    for (size_t i = 0; i < n; ++i) {  // R, G, B: G the high byte, B the low one
      const unsigned raw =
          (static_cast<unsigned>(image.samples[3 * i + 1]) << 8) | image.samples[3 * i + 2];
      depth.depth_mm[i] = RawToDepthMm(raw, format.unit_mm);
    }
  } else {
    for (size_t i = 0; i < n; ++i)
      depth.depth_mm[i] = RawToDepthMm(image.samples[i], format.unit_mm);
  }
  return depth;
}

DepthImage ReadDepthPng(const fs::path& file, const CameraIntrinsics& camera,
                        const DepthFormat& format) {
  const std::string bytes = ReadWholeFile(file);
  return DecodeDepthPng(
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()),
      camera, file.string(), format);
}

void WriteDepthPng(const fs::path& file, int width, int height, const std::vector<uint16_t>& raw) {
  if (width <= 0 || height <= 0) {
    throw DataError(
        fmt::format("{}: image size {}x{} is not positive", file.string(), width, height));
  }
  if (raw.size() != static_cast<size_t>(width) * height) {
    throw DataError(fmt::format("{}: {} depth values for a {}x{} image ({} expected)",
                                file.string(), raw.size(), width, height,
                                static_cast<size_t>(width) * height));
  }
  WritePng(file, width, height, 1, 16, raw);
}

}  // namespace handtrack::datasets
