// Time-of-flight-like sensor noise, deterministic for a given seed.
#pragma once

#include <cstdint>
#include <vector>

#include "tracker/depth_image.h"

namespace handtrack::datasets {

struct TofNoiseOptions {
  double sigma_at_300mm = 1.2;        // Gaussian depth noise, sigma = 1.2 mm * (z / 300 mm)^2
  double flying_jump_mm = 20.0;       // a depth jump over this to a 4-neighbour makes flying pixels
  double flying_probability = 0.5;    // chance that a pixel at such a jump mixes both depths
  double dropout_probability = 0.01;  // random "no measurement"
};

// Small, fully specified generator (SplitMix64): the same bytes on every platform and
// standard library, unlike std::normal_distribution.
class NoiseRng {
 public:
  explicit NoiseRng(uint64_t seed) : state_(seed) {}
  uint64_t Next();
  double Uniform();   // [0, 1)
  double Gaussian();  // standard normal (Box-Muller)

 private:
  uint64_t state_;
};

// Noisy raw 16-bit depth (mm; 32001 = no measurement) from a clean z-depth image (0 = no hit).
std::vector<uint16_t> ApplyTofNoise(const DepthImage& clean, const TofNoiseOptions& options,
                                    uint64_t seed);

}  // namespace handtrack::datasets
