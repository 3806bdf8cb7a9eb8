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
//
// The held object (ObjectMaskFromColour) is what may hide the hand: a pixel with depth
// that is not hand and is either
//   saturation < 0.2 and value >= 0.2        (the white foam, also in shade), or
//   hue in [330, 360) or [0, 15], saturation > 0.6 and value >= 0.2   (the red bar).
// The wristband (blue) and the forearm below the colour image (black) are neither; skin
// highlights at the hand's edge can fall under the first clause.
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

struct ObjectColourRule {
  double min_value = 0.2;
  double max_white_saturation = 0.2;  // the foam: at most this saturated
  double min_red_hue_deg = 330;       // the bar: hue in [min_red_hue_deg, 360) ...
  double max_red_hue_deg = 15;        // ... or [0, max_red_hue_deg]
  double min_red_saturation = 0.6;    // ... and more saturated than this
};

// The rules on one 8-bit RGB pixel.
bool IsHandColour(uint8_t r, uint8_t g, uint8_t b, const HandColourRule& rule = {});
bool IsObjectColour(uint8_t r, uint8_t g, uint8_t b, const ObjectColourRule& rule = {});

// Row-major mask (1 = hand) of depth's size from rgb (R, G, B per pixel, the same size,
// registered to depth): the colour rule where the depth is valid (> 0), 0 elsewhere.
// Throws std::invalid_argument when rgb is not 3 * width * height samples.
std::vector<uint8_t> HandMaskFromColour(std::span<const uint16_t> rgb, const DepthImage& depth,
                                        const HandColourRule& rule = {});

// The same for the object: the object rule where the depth is valid and hand_mask (of
// HandMaskFromColour) is 0. Throws like HandMaskFromColour, and when hand_mask is not
// width * height.
std::vector<uint8_t> ObjectMaskFromColour(std::span<const uint16_t> rgb, const DepthImage& depth,
                                          const std::vector<uint8_t>& hand_mask,
                                          const ObjectColourRule& rule = {});

}  // namespace handtrack::datasets
