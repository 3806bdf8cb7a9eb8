#include "datasets/hand_mask_rule.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace handtrack::datasets {

bool IsHandColour(uint8_t r, uint8_t g, uint8_t b, const HandColourRule& rule) {
  const int max = std::max({r, g, b}), min = std::min({r, g, b});
  const double value = max / 255.0;
  if (value < rule.min_value) return false;
  const double saturation = double(max - min) / max;
  if (saturation < rule.min_saturation) return false;
  // Only red-dominant pixels can be skin: hue in [300, 360) or [0, 60).
  if (max != r || max == min) return false;
  double hue_deg = 60.0 * (int(g) - int(b)) / (max - min);
  if (hue_deg < 0) hue_deg += 360;
  if (hue_deg <= rule.max_hue_deg) return saturation <= rule.max_saturation;
  if (hue_deg >= rule.min_pink_hue_deg) return saturation <= rule.max_pink_saturation;
  return false;
}

std::vector<uint8_t> HandMaskFromColour(std::span<const uint16_t> rgb, const DepthImage& depth,
                                        const HandColourRule& rule) {
  const size_t pixels = size_t(depth.width) * depth.height;
  if (rgb.size() != 3 * pixels) {
    throw std::invalid_argument(fmt::format("colour image has {} samples, the {}x{} depth needs {}",
                                            rgb.size(), depth.width, depth.height, 3 * pixels));
  }
  std::vector<uint8_t> mask(pixels, 0);
  for (size_t i = 0; i < pixels; ++i) {
    if (depth.depth_mm[i] <= 0) continue;
    mask[i] =
        IsHandColour(uint8_t(rgb[3 * i]), uint8_t(rgb[3 * i + 1]), uint8_t(rgb[3 * i + 2]), rule);
  }
  return mask;
}

}  // namespace handtrack::datasets
