// An inclusive rectangle of pixels: where preprocessing finds data, and, with two hands,
// the part of the image near one hand's model (hand_tracker.cc).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace handtrack {

// Inclusive pixel rectangle; empty when u1 < u0 or v1 < v0.
struct PixelBox {
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;

  bool empty() const { return u1 < u0 || v1 < v0; }
  bool Contains(double u_px, double v_px) const {
    return u_px >= u0 && u_px <= u1 && v_px >= v0 && v_px <= v1;
  }
  // The box of both; an empty one adds nothing.
  PixelBox United(const PixelBox& b) const {
    if (empty()) return b;
    if (b.empty()) return *this;
    return {std::min(u0, b.u0), std::min(v0, b.v0), std::max(u1, b.u1), std::max(v1, b.v1)};
  }
  // Grown by `factor` times its width (height) on the left and right (top and bottom),
  // clipped to a width x height image. Empty stays empty.
  PixelBox Grown(double factor, int width, int height) const {
    if (empty()) return *this;
    const int gu = static_cast<int>(std::floor(factor * (u1 - u0))),
              gv = static_cast<int>(std::floor(factor * (v1 - v0)));
    return {std::max(0, u0 - gu), std::max(0, v0 - gv), std::min(width - 1, u1 + gu),
            std::min(height - 1, v1 + gv)};
  }
};

// The box of a row-major mask's set pixels (whole rows of width); empty when none is set.
inline PixelBox MaskBox(const std::vector<uint8_t>& mask, int width) {
  PixelBox box;
  if (width <= 0) return box;
  const int height = static_cast<int>(mask.size() / static_cast<size_t>(width));
  box.u0 = width, box.v0 = height;
  for (int v = 0; v < height; ++v) {
    const uint8_t* row = mask.data() + static_cast<size_t>(v) * width;
    // A row with nothing set is passed over by an OR of its bytes, which vectorises.
    uint8_t any = 0;
    for (int u = 0; u < width; ++u) any |= row[u];
    if (!any) continue;
    int first = 0, last = width - 1;
    while (!row[first]) ++first;
    while (!row[last]) --last;
    box.u0 = std::min(box.u0, first), box.u1 = std::max(box.u1, last);
    box.v0 = std::min(box.v0, v), box.v1 = v;
  }
  return box.u1 < 0 ? PixelBox{} : box;
}

}  // namespace handtrack
