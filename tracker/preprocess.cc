#include "tracker/preprocess.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace handtrack {

double Overlap2d(double du, double dv, double sigma1, double sigma2) {
  const double s1 = sigma1 * sigma1, s2 = sigma2 * sigma2, s = s1 + s2;
  return 2.0 * std::numbers::pi * s1 * s2 / s * std::exp(-(du * du + dv * dv) / (2.0 * s));
}

DepthImage FilterDepth(const DepthImage& depth, const PreprocessOptions& options) {
  DepthImage cut(depth.width, depth.height);
  for (size_t i = 0; i < depth.depth_mm.size(); ++i) {
    const float d = depth.depth_mm[i];
    cut.depth_mm[i] = (d >= options.near_mm && d <= options.far_mm) ? d : 0.f;
  }
  if (options.median_size <= 1) return cut;
  const int r = options.median_size / 2;
  const int window = options.median_size * options.median_size;
  DepthImage out(depth.width, depth.height);
  std::array<float, 49> values;
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      int n = 0;
      for (int dv = -r; dv <= r; ++dv) {
        const int vv = v + dv;
        if (vv < 0 || vv >= depth.height) continue;
        for (int du = -r; du <= r; ++du) {
          const int uu = u + du;
          if (uu < 0 || uu >= depth.width) continue;
          const float d = cut.at(uu, vv);
          if (d > 0) values[n++] = d;
        }
      }
      if (2 * n <= window) continue;  // mostly invalid: stays invalid
      std::nth_element(values.begin(), values.begin() + n / 2, values.begin() + n);
      out.at(u, v) = values[n / 2];
    }
  }
  return out;
}

void CutForearm(DepthImage& filtered, const CameraIntrinsics& camera, const Eigen::Vector3d& wrist,
                const Eigen::Vector3d& towards_elbow, double margin_mm) {
  const double limit = wrist.dot(towards_elbow) + margin_mm;
  for (int v = 0; v < filtered.height; ++v) {
    for (int u = 0; u < filtered.width; ++u) {
      float& d = filtered.at(u, v);
      if (d > 0 && camera.Unproject(u, v, d).dot(towards_elbow) > limit) d = 0;
    }
  }
}

namespace {

// Per-cell statistics of valid pixels for one pyramid level.
struct Level {
  int cells_u = 0, cells_v = 0, size = 1;
  std::vector<float> min, max;
  std::vector<double> sum;
  std::vector<int> count;
};

void Subdivide(const std::vector<Level>& levels, int level, int cu, int cv,
               const CameraIntrinsics& camera, const PreprocessOptions& o,
               std::vector<ImageGaussian>& out) {
  const Level& l = levels[level];
  if (cu >= l.cells_u || cv >= l.cells_v) return;
  const size_t i = static_cast<size_t>(cv) * l.cells_u + cu;
  if (l.count[i] == 0) return;
  const bool leaf = l.size <= o.min_leaf_px || l.max[i] - l.min[i] < o.quadtree_c_mm;
  if (!leaf) {
    for (int k = 0; k < 4; ++k)
      Subdivide(levels, level - 1, 2 * cu + (k & 1), 2 * cv + (k >> 1), camera, o, out);
    return;
  }
  // Pixel centres of the cell span [cu * size, (cu + 1) * size - 1].
  const double a = l.size;
  const double u = cu * a + 0.5 * (a - 1), v = cv * a + 0.5 * (a - 1),
               depth = l.sum[i] / l.count[i];
  out.push_back({u, v, a / std::numbers::sqrt2, depth, camera.Unproject(u, v, depth)});
}

}  // namespace

ImageMixture BuildImageMixture(const DepthImage& filtered, const CameraIntrinsics& camera,
                               const PreprocessOptions& options) {
  // Level 0 holds single pixels; level k cells of 2^k pixels, built by decimation.
  std::vector<Level> levels;
  Level base;
  base.cells_u = filtered.width, base.cells_v = filtered.height, base.size = 1;
  const size_t n = filtered.depth_mm.size();
  base.min.resize(n), base.max.resize(n), base.sum.resize(n), base.count.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const float d = filtered.depth_mm[i];
    const bool valid = d > 0;
    base.min[i] = valid ? d : std::numeric_limits<float>::infinity();
    base.max[i] = valid ? d : -std::numeric_limits<float>::infinity();
    base.sum[i] = valid ? d : 0.0;
    base.count[i] = valid ? 1 : 0;
  }
  levels.push_back(std::move(base));
  while (levels.back().size < options.max_leaf_px) {
    const Level& f = levels.back();
    Level c;
    c.size = f.size * 2;
    c.cells_u = (f.cells_u + 1) / 2, c.cells_v = (f.cells_v + 1) / 2;
    const size_t m = static_cast<size_t>(c.cells_u) * c.cells_v;
    c.min.assign(m, std::numeric_limits<float>::infinity());
    c.max.assign(m, -std::numeric_limits<float>::infinity());
    c.sum.assign(m, 0.0);
    c.count.assign(m, 0);
    for (int v = 0; v < f.cells_v; ++v) {
      for (int u = 0; u < f.cells_u; ++u) {
        const size_t src = static_cast<size_t>(v) * f.cells_u + u;
        const size_t dst = static_cast<size_t>(v / 2) * c.cells_u + u / 2;
        c.min[dst] = std::min(c.min[dst], f.min[src]);
        c.max[dst] = std::max(c.max[dst], f.max[src]);
        c.sum[dst] += f.sum[src];
        c.count[dst] += f.count[src];
      }
    }
    levels.push_back(std::move(c));
  }
  ImageMixture mixture;
  const int top = static_cast<int>(levels.size()) - 1;
  for (int cv = 0; cv < levels[top].cells_v; ++cv) {
    for (int cu = 0; cu < levels[top].cells_u; ++cu)
      Subdivide(levels, top, cu, cv, camera, options, mixture.gaussians);
  }
  for (const ImageGaussian& a : mixture.gaussians) {
    for (const ImageGaussian& b : mixture.gaussians) {
      mixture.self_overlap += Overlap2d(a.u_px - b.u_px, a.v_px - b.v_px, a.sigma_px, b.sigma_px);
    }
  }
  return mixture;
}

}  // namespace handtrack
