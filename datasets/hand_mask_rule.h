// A hand mask from a colour image registered to the depth image: a per-pixel colour rule
// for the vendored real sequences (tests/data/real_sequences: a right hand holding a red
// bar or a white foam block, a blue wristband, the background already removed).
//
// In HSV (hue in degrees, saturation and value in 0..1, of 8-bit RGB), a pixel is skin when
//   value >= 0.2                    (not the removed background, not deep shadow), and
//   saturation >= 0.12              (not the white foam, nor grey), and either
//   hue in [0, 40] and saturation <= 0.6      (skin is orange-red, less saturated than
//                                              the red bar: the bar is 0.73-0.92), or
//   hue in [340, 360) and saturation <= 0.4   (pinkish skin; the bar's hue is 350-358,
//                                              so here only weakly saturated pixels).
// Blue (the wristband) and the forearm below the colour image's edge (black) are never
// skin. A pixel without a depth measurement is never hand (HandMaskFromColour).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tracker/depth_image.h"

namespace handtrack::datasets {

struct HandColourRule {
  double min_value = 0.2;
  double min_saturation = 0.12;
  double max_hue_deg = 40;           // orange-red skin: hue in [0, max_hue_deg]
  double max_saturation = 0.6;       // ... at most this saturated
  double min_pink_hue_deg = 340;     // pinkish skin: hue in [min_pink_hue_deg, 360)
  double max_pink_saturation = 0.4;  // ... at most this saturated
};

// The rule on one 8-bit RGB pixel.
bool IsHandColour(uint8_t r, uint8_t g, uint8_t b, const HandColourRule& rule = {});

// Row-major mask (1 = hand) of depth's size from rgb (R, G, B per pixel, the same size,
// registered to depth): the colour rule where the depth is valid (> 0), 0 elsewhere.
// Throws std::invalid_argument when rgb is not 3 * width * height samples.
std::vector<uint8_t> HandMaskFromColour(std::span<const uint16_t> rgb, const DepthImage& depth,
                                        const HandColourRule& rule = {});

}  // namespace handtrack::datasets
