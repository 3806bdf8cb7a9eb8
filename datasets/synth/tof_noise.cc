#include "datasets/synth/tof_noise.h"

#include <cmath>
#include <numbers>

#include "datasets/depth_png.h"

namespace handtrack::datasets {

uint64_t NoiseRng::Next() {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double NoiseRng::Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

double NoiseRng::Gaussian() {
  const double u1 = 1.0 - Uniform();  // (0, 1]
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::vector<uint16_t> ApplyTofNoise(const DepthImage& clean, const TofNoiseOptions& options,
                                    uint64_t seed) {
  NoiseRng rng(seed);
  const int w = clean.width, h = clean.height;
  std::vector<uint16_t> raw(static_cast<size_t>(w) * h, kNoDepth);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      double z = clean.at(u, v);
      // Each pixel draws the same number of random values, so that one pixel's outcome
      // does not shift the stream of the next.
      const double flying_draw = rng.Uniform();
      const double mix = rng.Uniform();
      const double gaussian = rng.Gaussian();
      const double dropout_draw = rng.Uniform();
      if (z <= 0) continue;
      // Flying pixel: the sensor integrates light from both sides of a depth edge.
      double other = z;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int uu = u + du[k], vv = v + dv[k];
        if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
        const double n = clean.at(uu, vv);
        if (n > 0 && std::abs(n - z) > std::abs(other - z)) other = n;
      }
      if (std::abs(other - z) > options.flying_jump_mm &&
          flying_draw < options.flying_probability) {
        z = mix * z + (1 - mix) * other;
      }
      const double sigma = options.sigma_at_300mm * (z / 300.0) * (z / 300.0);
      z += sigma * gaussian;
      if (dropout_draw < options.dropout_probability) continue;
      const long mm = std::lround(z);
      if (mm > 0 && mm < kNoDepth) raw[static_cast<size_t>(v) * w + u] = static_cast<uint16_t>(mm);
    }
  }
  return raw;
}

}  // namespace handtrack::datasets
