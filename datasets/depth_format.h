// How a depth PNG stores z-depth: the pixel encoding and the size of one raw unit. Set per
// dataset by camera.json ("depth_encoding", "depth_unit_mm"; camera_file.h).
//
//   u16      16-bit single-channel PNG, depth = raw x unit_mm (Dexter 1, SR300, SR305,
//            HANDS2017). The default.
//   nyu_rgb  8-bit 3-channel PNG of the NYU Hand Pose Dataset: raw = (G << 8) | B, red
//            unused, depth = raw x unit_mm.
//
// No measurement, in every encoding: raw 0, and any depth of kNoDepthMm (32001 mm) or
// more. The second is Dexter 1's rule (its Senz3D writes codes >= 32001 for "no
// measurement"), applied in millimetres after scaling: with 1 mm units it is exactly
// Dexter's raw-code rule, as before; with finer units the 16-bit range ends below it
// (0.125 mm: 8.19 m), so every nonzero code is a depth; and a reading of 32 m or more is
// no measurement of any close-range sensor, so dropping it never loses data.
#pragma once

#include <optional>
#include <string>

namespace handtrack::datasets {

enum class DepthEncoding { kU16, kNyuRgb };

// "u16", "nyu_rgb".
const char* DepthEncodingName(DepthEncoding encoding);
std::optional<DepthEncoding> ParseDepthEncoding(const std::string& name);
// The accepted names, for error messages: "u16, nyu_rgb".
std::string DepthEncodingNames();

inline constexpr double kNoDepthMm = 32001;

struct DepthFormat {
  DepthEncoding encoding = DepthEncoding::kU16;
  double unit_mm = 1.0;  // millimetres per raw unit; finite and > 0
};

// Depth in mm of one raw code; 0 for "no measurement" (see above).
inline float RawToDepthMm(unsigned raw, double unit_mm) {
  const double mm = raw * unit_mm;
  return (raw == 0 || mm >= kNoDepthMm) ? 0.f : static_cast<float>(mm);
}

}  // namespace handtrack::datasets
