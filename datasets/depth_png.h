// Depth PNGs: read and decoded into a DepthImage in a DepthFormat (depth_format.h), and
// written as raw 16-bit codes (Dexter 1's own encoding). Every function here throws
// DataError on bad input, with a message naming the file (or source) and the problem.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "datasets/data_error.h"
#include "datasets/depth_format.h"
#include "tracker/depth_image.h"

namespace handtrack::datasets {

inline constexpr uint16_t kNoDepth = 32001;  // first raw value that means "no measurement"

// Reads one depth PNG in `format` (default: 16-bit mm) and checks it has the camera's size.
DepthImage ReadDepthPng(const std::filesystem::path& file, const CameraIntrinsics& camera,
                        const DepthFormat& format = {});
// The same on the bytes of a PNG file in memory (what ReadDepthPng calls). The size in the
// PNG header is checked before decoding; `source_name` names the bytes in messages.
DepthImage DecodeDepthPng(std::span<const uint8_t> bytes, const CameraIntrinsics& camera,
                          const std::string& source_name, const DepthFormat& format = {});
// Writes raw 16-bit values (kNoDepth for "no measurement"), row-major.
void WriteDepthPng(const std::filesystem::path& file, int width, int height,
                   const std::vector<uint16_t>& raw);

}  // namespace handtrack::datasets
