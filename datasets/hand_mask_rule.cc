#include "datasets/hand_mask_rule.h"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace handtrack::datasets {

namespace {

struct Hsv {
  double value = 0, saturation = 0;
  std::optional<double> red_hue_deg;  // of a red-dominant colour only: in [300, 360) or [0, 60)
};

Hsv ToHsv(uint8_t r, uint8_t g, uint8_t b) {
  const int max = std::max({r, g, b}), min = std::min({r, g, b});
  Hsv hsv{max / 255.0, max > 0 ? double(max - min) / max : 0.0, std::nullopt};
  if (max == r && max != min) {
    double hue_deg = 60.0 * (int(g) - int(b)) / (max - min);
    hsv.red_hue_deg = hue_deg < 0 ? hue_deg + 360 : hue_deg;
  }
  return hsv;
}

void CheckColourSize(std::span<const uint16_t> rgb, const DepthImage& depth) {
  const size_t pixels = size_t(depth.width) * depth.height;
  if (rgb.size() != 3 * pixels) {
    throw std::invalid_argument(fmt::format("colour image has {} samples, the {}x{} depth needs {}",
                                            rgb.size(), depth.width, depth.height, 3 * pixels));
  }
}

}  // namespace

bool IsHandColour(uint8_t r, uint8_t g, uint8_t b, const HandColourRule& rule) {
  const Hsv hsv = ToHsv(r, g, b);
  if (hsv.value < rule.min_value || hsv.saturation < rule.min_saturation) return false;
  if (!hsv.red_hue_deg) return false;  // only red-dominant pixels can be skin
  if (*hsv.red_hue_deg <= rule.max_hue_deg) return hsv.saturation <= rule.max_saturation;
  if (*hsv.red_hue_deg >= rule.min_pink_hue_deg) return hsv.saturation <= rule.max_pink_saturation;
  return false;
}

bool IsObjectColour(uint8_t r, uint8_t g, uint8_t b, const ObjectColourRule& rule) {
  const Hsv hsv = ToHsv(r, g, b);
  if (hsv.value < rule.min_value) return false;
  if (hsv.saturation < rule.max_white_saturation) return true;
  return hsv.red_hue_deg && hsv.saturation > rule.min_red_saturation &&
         (*hsv.red_hue_deg >= rule.min_red_hue_deg || *hsv.red_hue_deg <= rule.max_red_hue_deg);
}

std::vector<uint8_t> HandMaskFromColour(std::span<const uint16_t> rgb, const DepthImage& depth,
                                        const HandColourRule& rule) {
  CheckColourSize(rgb, depth);
  const size_t pixels = size_t(depth.width) * depth.height;
  std::vector<uint8_t> mask(pixels, 0);
  for (size_t i = 0; i < pixels; ++i) {
    if (depth.depth_mm[i] <= 0) continue;
    mask[i] =
        IsHandColour(uint8_t(rgb[3 * i]), uint8_t(rgb[3 * i + 1]), uint8_t(rgb[3 * i + 2]), rule);
  }
  return mask;
}

std::vector<uint8_t> ObjectMaskFromColour(std::span<const uint16_t> rgb, const DepthImage& depth,
                                          const std::vector<uint8_t>& hand_mask,
                                          const ObjectColourRule& rule) {
  CheckColourSize(rgb, depth);
  const size_t pixels = size_t(depth.width) * depth.height;
  if (hand_mask.size() != pixels) {
    throw std::invalid_argument(fmt::format("hand mask has {} pixels, the {}x{} depth {}",
                                            hand_mask.size(), depth.width, depth.height, pixels));
  }
  std::vector<uint8_t> mask(pixels, 0);
  for (size_t i = 0; i < pixels; ++i) {
    if (depth.depth_mm[i] <= 0 || hand_mask[i]) continue;
    mask[i] =
        IsObjectColour(uint8_t(rgb[3 * i]), uint8_t(rgb[3 * i + 1]), uint8_t(rgb[3 * i + 2]), rule);
  }
  return mask;
}

}  // namespace handtrack::datasets
