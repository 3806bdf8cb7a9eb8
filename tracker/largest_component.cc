#include "tracker/largest_component.h"

#include <cmath>
#include <vector>

namespace handtrack {

void KeepLargestComponent(DepthImage& filtered, double max_step_mm) {
  const int w = filtered.width, h = filtered.height;
  const size_t n = filtered.depth_mm.size();
  if (n != static_cast<size_t>(w) * h) return;
  std::vector<int> label(n, -1);
  std::vector<size_t> stack;
  int best = -1;
  size_t best_size = 0;
  int next = 0;
  for (size_t seed = 0; seed < n; ++seed) {
    if (!(filtered.depth_mm[seed] > 0) || label[seed] >= 0) continue;
    const int id = next++;
    size_t size = 0;
    label[seed] = id;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      ++size;
      const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
      const float d = filtered.depth_mm[i];
      auto visit = [&](bool inside, size_t j) {
        if (!inside || label[j] >= 0) return;
        const float dj = filtered.depth_mm[j];
        if (dj > 0 && std::abs(dj - d) < max_step_mm) {
          label[j] = id;
          stack.push_back(j);
        }
      };
      visit(u > 0, i - 1);
      visit(u + 1 < w, i + 1);
      visit(v > 0, i - w);
      visit(v + 1 < h, i + w);
    }
    if (size > best_size) best = id, best_size = size;
  }
  for (size_t i = 0; i < n; ++i) {
    if (label[i] != best) filtered.depth_mm[i] = 0.f;
  }
}

}  // namespace handtrack
