// How much two hands overlap in the image, per frame of a two-hand sequence
// (annotations/hands_overlap.txt, dexter_reader.h): each hand (its digits and palm, not
// the forearm) is rendered alone, noise-free, and the count is the number of pixels that
// have a pixel of each hand's silhouette within kHandsOverlapMarginPx (Chebyshev
// distance). It is non-zero when one hand occludes the other or their silhouettes come
// within 2 * kHandsOverlapMarginPx = 4 px of each other; a pixel where they overlap
// counts once.
#pragma once

#include "tracker/depth_image.h"

namespace handtrack::datasets {

inline constexpr int kHandsOverlapMarginPx = 2;

// `a` and `b`: depth of each hand alone (0 = not the hand), the same size.
int HandsOverlapPx(const DepthImage& a, const DepthImage& b, int margin_px = kHandsOverlapMarginPx);

}  // namespace handtrack::datasets
