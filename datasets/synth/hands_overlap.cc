#include "datasets/synth/hands_overlap.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace handtrack::datasets {
namespace {

// The silhouette grown by `margin` px in x and y (a square structuring element).
std::vector<uint8_t> Dilated(const DepthImage& d, int margin) {
  const int w = d.width, h = d.height;
  std::vector<uint8_t> rows(static_cast<size_t>(w) * h, 0), out(rows.size(), 0);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (d.at(u, v) <= 0) continue;
      for (int x = std::max(0, u - margin); x <= std::min(w - 1, u + margin); ++x)
        rows[static_cast<size_t>(v) * w + x] = 1;
    }
  }
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (!rows[static_cast<size_t>(v) * w + u]) continue;
      for (int y = std::max(0, v - margin); y <= std::min(h - 1, v + margin); ++y)
        out[static_cast<size_t>(y) * w + u] = 1;
    }
  }
  return out;
}

}  // namespace

int HandsOverlapPx(const DepthImage& a, const DepthImage& b, int margin_px) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("HandsOverlapPx: images of different sizes");
  const std::vector<uint8_t> da = Dilated(a, margin_px), db = Dilated(b, margin_px);
  int count = 0;
  for (size_t i = 0; i < da.size(); ++i) count += da[i] & db[i];
  return count;
}

}  // namespace handtrack::datasets
