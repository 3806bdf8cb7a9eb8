#include "tracker/preprocess.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "tracker/pair_sums.h"
#include "tracker/pixel_box.h"

namespace handtrack {

double Overlap2d(double du, double dv, double sigma1, double sigma2) {
  const double s1 = sigma1 * sigma1, s2 = sigma2 * sigma2, s = s1 + s2;
  return 2.0 * std::numbers::pi * s1 * s2 / s * std::exp(-(du * du + dv * dv) / (2.0 * s));
}

namespace {

// Range cut into `out` (same size as `depth`); returns the box of the pixels kept.
PixelBox RangeCut(const DepthImage& depth, const PreprocessOptions& o, DepthImage& out) {
  out.width = depth.width, out.height = depth.height;
  out.depth_mm.resize(depth.depth_mm.size());
  const float near = static_cast<float>(o.near_mm), far = static_cast<float>(o.far_mm);
  std::vector<uint8_t> column_valid(depth.width, 0);
  PixelBox box;
  box.v0 = depth.height;
  for (int v = 0; v < depth.height; ++v) {
    const float* in = &depth.depth_mm[static_cast<size_t>(v) * depth.width];
    float* cut = &out.depth_mm[static_cast<size_t>(v) * depth.width];
    uint8_t row_valid = 0;
    for (int u = 0; u < depth.width; ++u) {             // branch-free, so that it vectorises
      const bool keep = in[u] >= near && in[u] <= far;  // false for NaN
      cut[u] = keep ? in[u] : 0.f;
      column_valid[u] |= keep;
      row_valid |= keep;
    }
    if (row_valid) box.v0 = std::min(box.v0, v), box.v1 = v;
  }
  if (box.v1 < box.v0) return PixelBox{};
  box.u0 = static_cast<int>(std::find(column_valid.begin(), column_valid.end(), 1) -
                            column_valid.begin());
  box.u1 = static_cast<int>(column_valid.rend() -
                            std::find(column_valid.rbegin(), column_valid.rend(), 1)) -
           1;
  return box;
}

void Sort2(float& a, float& b) {
  const float lo = std::min(a, b), hi = std::max(a, b);
  a = lo, b = hi;
}

// Sorts nine values in place by a 25-exchange network (rows, columns, then diagonals of
// the 3x3 window; valid by the 0-1 principle, and tests/tracker_test.cc compares the
// filter with a plain median). No branches, so the rows of an image vectorise.
void Sort9(float& x0, float& x1, float& x2, float& x3, float& x4, float& x5, float& x6, float& x7,
           float& x8) {
  Sort2(x0, x1), Sort2(x3, x4), Sort2(x6, x7), Sort2(x1, x2), Sort2(x4, x5), Sort2(x7, x8);
  Sort2(x0, x1), Sort2(x3, x4), Sort2(x6, x7);  // rows
  Sort2(x0, x3), Sort2(x3, x6), Sort2(x0, x3), Sort2(x1, x4), Sort2(x4, x7), Sort2(x1, x4);
  Sort2(x2, x5), Sort2(x5, x8), Sort2(x2, x5);  // columns
  Sort2(x1, x3), Sort2(x5, x7), Sort2(x2, x6), Sort2(x4, x6), Sort2(x2, x4), Sort2(x2, x3);
  Sort2(x5, x6);
}

// Median over the valid pixels of each window, for the pixels of `box` (outside it every
// pixel is invalid); a pixel stays valid only when most of its window is valid.
void MedianFilterInPlace(DepthImage& image, int size, PixelBox box) {
  const int r = size / 2, window = size * size;
  // A copy of the box and a border of r zeros, so that windows need no bounds checks.
  const int w = box.u1 - box.u0 + 1 + 2 * r, h = box.v1 - box.v0 + 1 + 2 * r;
  std::vector<float> pad(static_cast<size_t>(w) * h, 0.f);
  for (int v = box.v0; v <= box.v1; ++v)
    std::copy_n(&image.depth_mm[static_cast<size_t>(v) * image.width + box.u0], box.u1 - box.u0 + 1,
                &pad[static_cast<size_t>(v - box.v0 + r) * w + r]);
  auto at = [&](int u, int v) { return pad[static_cast<size_t>(v) * w + u]; };
  // The median over the valid pixels of the window at (u, v), when most of it is valid.
  auto partial_median = [&](int u, int v) {
    std::array<float, 49> values;
    int n = 0;
    for (int dv = -r; dv <= r; ++dv)
      for (int du = -r; du <= r; ++du)
        if (const float d = at(u + du, v + dv); d > 0) values[n++] = d;
    if (2 * n <= window) return 0.f;
    std::nth_element(values.begin(), values.begin() + n / 2, values.begin() + n);
    return values[n / 2];
  };
  for (int v = r; v < h - r; ++v) {
    float* dst = &image.depth_mm[static_cast<size_t>(v - r + box.v0) * image.width + box.u0 - r];
    if (size != 3) {
      for (int u = r; u < w - r; ++u) dst[u] = partial_median(u, v);
      continue;
    }
    // 3x3, vectorised over the row: invalid pixels become +inf and the window is sorted;
    // with n valid pixels the median of the valid ones is then the n/2-th value.
    const float *a = &pad[static_cast<size_t>(v - 1) * w], *b = a + w, *c = b + w;
    const float inf = std::numeric_limits<float>::infinity();
    for (int u = 1; u < w - 1; ++u) {
      const int n = (a[u - 1] > 0) + (a[u] > 0) + (a[u + 1] > 0) + (b[u - 1] > 0) + (b[u] > 0) +
                    (b[u + 1] > 0) + (c[u - 1] > 0) + (c[u] > 0) + (c[u + 1] > 0);
      auto or_inf = [inf](float d) { return d > 0 ? d : inf; };
      float x0 = or_inf(a[u - 1]), x1 = or_inf(a[u]), x2 = or_inf(a[u + 1]);
      float x3 = or_inf(b[u - 1]), x4 = or_inf(b[u]), x5 = or_inf(b[u + 1]);
      float x6 = or_inf(c[u - 1]), x7 = or_inf(c[u]), x8 = or_inf(c[u + 1]);
      Sort9(x0, x1, x2, x3, x4, x5, x6, x7, x8);
      dst[u] = 2 * n <= window ? 0.f : (n >= 8 ? x4 : (n >= 6 ? x3 : x2));
    }
  }
}

}  // namespace

void FilterDepth(const DepthImage& depth, const PreprocessOptions& options, DepthImage& out) {
  const PixelBox valid = RangeCut(depth, options, out);
  if (options.median_size <= 1 || valid.empty()) return;
  const int r = options.median_size / 2;
  MedianFilterInPlace(
      out, options.median_size,
      {std::max(0, valid.u0 - r), std::max(0, valid.v0 - r),
       std::min(depth.width - 1, valid.u1 + r), std::min(depth.height - 1, valid.v1 + r)});
}

DepthImage FilterDepth(const DepthImage& depth, const PreprocessOptions& options) {
  DepthImage out;
  FilterDepth(depth, options, out);
  return out;
}

PixelBox ValidPixelBox(const DepthImage& filtered) {
  // (Pixels are 0 or positive, so a pixel is valid exactly when its bits are not all 0:
  // ORs of the bits, which vectorise, find the box.)
  std::vector<uint32_t> column_bits(filtered.width, 0);
  PixelBox box{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), -1, -1};
  for (int v = 0; v < filtered.height; ++v) {
    const float* row = &filtered.depth_mm[static_cast<size_t>(v) * filtered.width];
    uint32_t row_bits = 0;
    for (int u = 0; u < filtered.width; ++u) {
      const uint32_t bits = std::bit_cast<uint32_t>(row[u]);
      column_bits[u] |= bits, row_bits |= bits;
    }
    if (row_bits) box.v0 = std::min(box.v0, v), box.v1 = v;
  }
  for (int u = 0; u < filtered.width; ++u)
    if (column_bits[u]) box.u0 = std::min(box.u0, u), box.u1 = u;
  return box.u1 < 0 ? PixelBox{} : box;
}

void CutForearm(DepthImage& filtered, const CameraIntrinsics& camera, const Eigen::Vector3d& wrist,
                const Eigen::Vector3d& towards_elbow, double margin_mm, double max_radius_mm) {
  // Only the valid pixels can be cut: the rest of the image is not visited.
  const PixelBox valid = ValidPixelBox(filtered);
  if (valid.empty()) return;
  const int n = valid.u1 - valid.u0 + 1;
  // The point at (u, v, d) lies d (a_u + b_v) along towards_elbow.
  const double limit = wrist.dot(towards_elbow) + margin_mm;
  if (std::isfinite(max_radius_mm)) {
    // p = d (x_u, y_v, 1) - wrist: along = p . t, and the squared distance from the axis
    // |p|^2 - along^2, from per-column and per-row terms, with no branch, so that rows
    // vectorise.
    const double r2 = max_radius_mm * max_radius_mm, wrist_t = wrist.dot(towards_elbow);
    const double wrist2 = wrist.squaredNorm();
    std::vector<double> x(n);
    for (int u = 0; u < n; ++u) x[u] = (u + valid.u0 - camera.cx) / camera.fx;
    for (int v = valid.v0; v <= valid.v1; ++v) {
      const double y = (v - camera.cy) / camera.fy;
      const double b = towards_elbow.y() * y + towards_elbow.z(), c = wrist.y() * y + wrist.z();
      float* row = &filtered.depth_mm[static_cast<size_t>(v) * filtered.width + valid.u0];
      for (int u = 0; u < n; ++u) {
        const double d = row[u];
        const double along = d * (towards_elbow.x() * x[u] + b) - wrist_t;
        const double p2 =
            d * d * (x[u] * x[u] + y * y + 1) - 2 * d * (wrist.x() * x[u] + c) + wrist2;
        row[u] = d > 0 && along > margin_mm && p2 - along * along < r2 ? 0.f : row[u];
      }
    }
    return;
  }
  std::vector<double> a(n);
  for (int u = 0; u < n; ++u) a[u] = towards_elbow.x() * (u + valid.u0 - camera.cx) / camera.fx;
  for (int v = valid.v0; v <= valid.v1; ++v) {
    const double b = towards_elbow.y() * (v - camera.cy) / camera.fy + towards_elbow.z();
    float* row = &filtered.depth_mm[static_cast<size_t>(v) * filtered.width + valid.u0];
    for (int u = 0; u < n; ++u) row[u] = row[u] * (a[u] + b) > limit ? 0.f : row[u];
  }
}

namespace {

// Statistics of the valid pixels in each cell of one quadtree level, over a window of
// cells [cu0, cu0 + cells_u) x [cv0, cv0 + cells_v) that covers every valid pixel.
struct Level {
  int size = 1;  // cell side, pixels
  int cu0 = 0, cv0 = 0, cells_u = 0, cells_v = 0;
  std::vector<float> min, max;
  std::vector<double> sum;
  std::vector<int> count;

  void Resize(int s, int u0, int v0, int nu, int nv) {
    size = s, cu0 = u0, cv0 = v0, cells_u = nu, cells_v = nv;
    const size_t m = static_cast<size_t>(nu) * nv;
    min.assign(m, std::numeric_limits<float>::infinity());
    max.assign(m, -std::numeric_limits<float>::infinity());
    sum.assign(m, 0.0);
    count.assign(m, 0);
  }
  size_t Index(int cu, int cv) const {
    return static_cast<size_t>(cv - cv0) * cells_u + (cu - cu0);
  }
  void Add(size_t i, float lo, float hi, double s, int n) {
    min[i] = std::min(min[i], lo), max[i] = std::max(max[i], hi), sum[i] += s, count[i] += n;
  }
};

// preprocess.jitter_mm: a leaf's depth moved by up to amplitude_mm, a fixed pattern drawn
// from a hash (splitmix64) of the seed and the cell (its side and position).
double Jitter(double amplitude_mm, int seed, int size, int cu, int cv) {
  uint64_t h = (static_cast<uint64_t>(static_cast<uint32_t>(seed)) << 40) ^
               (static_cast<uint64_t>(size) << 32) ^ (static_cast<uint64_t>(cv) << 16) ^
               static_cast<uint64_t>(cu);
  h += 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
  h ^= h >> 31;
  const double unit = static_cast<double>(h >> 11) * 0x1.0p-53;  // [0, 1)
  return amplitude_mm * (2 * unit - 1);
}

void Subdivide(const std::vector<Level>& levels, int level, int cu, int cv,
               const CameraIntrinsics& camera, const PreprocessOptions& o,
               std::vector<ImageGaussian>& out) {
  const Level& l = levels[level];
  if (cu >= l.cu0 + l.cells_u || cv >= l.cv0 + l.cells_v) return;
  const size_t i = l.Index(cu, cv);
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
               depth = l.sum[i] / l.count[i] +
                       (o.jitter_mm > 0 ? Jitter(o.jitter_mm, o.jitter_seed, l.size, cu, cv) : 0);
  out.push_back({u, v, a / std::numbers::sqrt2, depth, camera.Unproject(u, v, depth)});
}

// E(C_I, C_I): every ordered pair, self included. The quadtree gives a few distinct
// sigmas (one per level), so the pairs are summed per pair of levels, each level's
// Gaussians sorted by u: the overlap factor is then a constant, and pairs further apart
// in u than sqrt(80 (s_a + s_b)) are skipped (exp(-40) = 4e-18 of the pair's peak, so the
// sum changes by less than 1e-15 relative).
double MixtureSelfOverlap(const ImageMixture& m) {
  struct Level {
    double s2;
    std::vector<double> u, v;  // sorted by u
  };
  std::vector<std::pair<double, Eigen::Index>> order;  // (sigma^2, index), then by u
  for (Eigen::Index i = 0; i < m.u_px.size(); ++i) order.emplace_back(m.sigma2_px2[i], i);
  std::sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : m.u_px[a.second] < m.u_px[b.second];
  });
  std::vector<Level> levels;
  for (const auto& [s2, i] : order) {
    if (levels.empty() || levels.back().s2 != s2) levels.push_back({s2, {}, {}});
    levels.back().u.push_back(m.u_px[i]), levels.back().v.push_back(m.v_px[i]);
  }
  double pairs = 0;  // sum over unordered pairs of distinct Gaussians, without 2 pi
  for (size_t la = 0; la < levels.size(); ++la) {
    for (size_t lb = la; lb < levels.size(); ++lb) {
      const Level &a = levels[la], &b = levels[lb];
      const double s = a.s2 + b.s2, reach = std::sqrt(80 * s);
      double sum = 0;
      for (size_t i = 0; i < a.u.size(); ++i) {
        auto lo = std::lower_bound(b.u.begin(), b.u.end(), a.u[i] - reach) - b.u.begin();
        const auto hi = std::upper_bound(b.u.begin(), b.u.end(), a.u[i] + reach) - b.u.begin();
        if (la == lb) lo = std::max<Eigen::Index>(lo, i + 1);
        if (lo < hi)
          sum += GaussSumOverRun(b.u.data(), b.v.data(), lo, hi, a.u[i], a.v[i], 0.5 / s);
      }
      pairs += a.s2 * b.s2 / s * sum;
    }
  }
  // Self terms: 2 pi S S / (2 S) = pi S, with S = sigma^2; each unordered pair twice.
  return std::numbers::pi * m.sigma2_px2.sum() + 2 * 2 * std::numbers::pi * pairs;
}

// The columns and the depth index of Gaussians already sorted by depth; no normaliser.
ImageMixture SortedMixture(std::vector<ImageGaussian> sorted) {
  ImageMixture m;
  m.gaussians = std::move(sorted);
  const Eigen::Index n = static_cast<Eigen::Index>(m.gaussians.size());
  m.u_px.resize(n), m.v_px.resize(n), m.sigma2_px2.resize(n), m.depth_mm.resize(n);
  m.x_mm.resize(n), m.y_mm.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const ImageGaussian& g = m.gaussians[i];
    m.u_px[i] = g.u_px, m.v_px[i] = g.v_px, m.sigma2_px2[i] = g.sigma_px * g.sigma_px;
    m.depth_mm[i] = g.depth_mm;
    m.x_mm[i] = g.point_in_camera.x(), m.y_mm[i] = g.point_in_camera.y();
  }
  int levels = 0;
  m.sigma2_levels_complete = true;
  for (Eigen::Index i = 0; i < n && m.sigma2_levels_complete; ++i) {
    const auto end = m.sigma2_levels.begin() + levels;
    if (std::find(m.sigma2_levels.begin(), end, m.sigma2_px2[i]) != end) continue;
    if (levels == ImageMixture::kMaxSigmaLevels)
      m.sigma2_levels_complete = false;
    else
      m.sigma2_levels[levels++] = m.sigma2_px2[i];
  }
  if (n > 0) {
    m.depth_origin_mm = m.depth_mm[0];
    auto bin = [&](double depth) {
      return static_cast<Eigen::Index>((depth - m.depth_origin_mm) *
                                       (1 / ImageMixture::kDepthBinMm));
    };
    const Eigen::Index bins = bin(m.depth_mm[n - 1]) + 1;
    m.depth_bin_start.assign(bins + 1, 0);
    for (Eigen::Index i = 0; i < n; ++i) ++m.depth_bin_start[bin(m.depth_mm[i]) + 1];
    for (Eigen::Index b = 1; b <= bins; ++b) m.depth_bin_start[b] += m.depth_bin_start[b - 1];
  }
  return m;
}

}  // namespace

ImageMixture MakeImageMixture(std::vector<ImageGaussian> gaussians) {
  std::stable_sort(
      gaussians.begin(), gaussians.end(),
      [](const ImageGaussian& a, const ImageGaussian& b) { return a.depth_mm < b.depth_mm; });
  ImageMixture m = SortedMixture(std::move(gaussians));
  m.self_overlap = MixtureSelfOverlap(m);
  return m;
}

ImageMixture PartInBox(const ImageMixture& whole, const PixelBox& box, PartNormaliser normaliser) {
  std::vector<ImageGaussian> inside;
  for (const ImageGaussian& g : whole.gaussians)
    if (box.Contains(g.u_px, g.v_px)) inside.push_back(g);
  ImageMixture part = SortedMixture(std::move(inside));
  part.self_overlap =
      normaliser == PartNormaliser::kWhole ? whole.self_overlap : MixtureSelfOverlap(part);
  return part;
}

ImageMixture BuildImageMixture(const DepthImage& filtered, const CameraIntrinsics& camera,
                               const PreprocessOptions& options) {
  // The root cells (max_leaf_px wide, from the image origin) that hold valid pixels.
  const int root = options.max_leaf_px;
  const PixelBox valid = ValidPixelBox(filtered);
  if (valid.empty()) return MakeImageMixture({});
  const int cu0 = valid.u0 / root, cv0 = valid.v0 / root, cu1 = valid.u1 / root,
            cv1 = valid.v1 / root;
  // Levels from the smallest cells that can be leaves up to the root cells, each over
  // the same window of pixels; the smallest is built from the pixels themselves.
  std::vector<Level> levels;
  for (int size = options.min_leaf_px == 1 ? 1 : std::min(2, root); size <= root; size *= 2) {
    const int per_root = root / size;
    levels.emplace_back().Resize(size, cu0 * per_root, cv0 * per_root, (cu1 - cu0 + 1) * per_root,
                                 (cv1 - cv0 + 1) * per_root);
  }
  Level& base = levels.front();
  const int v_end = std::min(filtered.height, (cv1 + 1) * root);
  const int u_end = std::min(filtered.width, (cu1 + 1) * root);
  const int u_begin = cu0 * root, v_begin = cv0 * root;
  // 2x2 cells wholly inside the image, without branches (the common case); none when the
  // smallest cells are single pixels.
  const bool pairs = base.size == 2;
  const int cells_u = pairs ? (u_end - u_begin) / 2 : 0,
            cells_v = pairs ? (v_end - v_begin) / 2 : 0;
  const float inf = std::numeric_limits<float>::infinity();
  for (int k = 0; k < cells_v; ++k) {
    const int v = v_begin + 2 * k;
    const float* r0 = &filtered.depth_mm[static_cast<size_t>(v) * filtered.width + u_begin];
    const float* r1 = r0 + filtered.width;
    const size_t out = base.Index(u_begin / 2, v / 2);
    for (int i = 0; i < cells_u; ++i) {
      const float p[4] = {r0[2 * i], r0[2 * i + 1], r1[2 * i], r1[2 * i + 1]};
      float lo = inf, hi = -inf;
      double sum = 0;
      int n = 0;
      for (const float d : p) {
        lo = std::min(lo, d > 0 ? d : inf), hi = std::max(hi, d > 0 ? d : -inf);
        sum += d, n += d > 0;  // invalid pixels are 0
      }
      base.min[out + i] = lo, base.max[out + i] = hi, base.sum[out + i] = sum;
      base.count[out + i] = n;
    }
  }
  // The pixels left, one by one: a last odd column or row at the image border, or all of
  // them for single-pixel cells.
  for (int v = v_begin; v < v_end; ++v) {
    const float* row = &filtered.depth_mm[static_cast<size_t>(v) * filtered.width];
    for (int u = v < v_begin + 2 * cells_v ? u_begin + 2 * cells_u : u_begin; u < u_end; ++u) {
      if (const float d = row[u]; d > 0)
        base.Add(base.Index(u / base.size, v / base.size), d, d, d, 1);
    }
  }
  // Each cell from its four children: every level covers the same whole root cells, so
  // the children always exist.
  for (size_t k = 1; k < levels.size(); ++k) {
    const Level& f = levels[k - 1];
    Level& c = levels[k];
    for (int j = 0; j < c.cells_v; ++j) {
      const size_t top = static_cast<size_t>(2 * j) * f.cells_u, bottom = top + f.cells_u;
      const size_t out = static_cast<size_t>(j) * c.cells_u;
      for (int i = 0; i < c.cells_u; ++i) {
        const size_t a = top + 2 * i, b = bottom + 2 * i;
        c.min[out + i] =
            std::min(std::min(f.min[a], f.min[a + 1]), std::min(f.min[b], f.min[b + 1]));
        c.max[out + i] =
            std::max(std::max(f.max[a], f.max[a + 1]), std::max(f.max[b], f.max[b + 1]));
        c.sum[out + i] = f.sum[a] + f.sum[a + 1] + f.sum[b] + f.sum[b + 1];
        c.count[out + i] = f.count[a] + f.count[a + 1] + f.count[b] + f.count[b + 1];
      }
    }
  }
  std::vector<ImageGaussian> gaussians;
  const int top = static_cast<int>(levels.size()) - 1;
  for (int cv = cv0; cv <= cv1; ++cv)
    for (int cu = cu0; cu <= cu1; ++cu) Subdivide(levels, top, cu, cv, camera, options, gaussians);
  return MakeImageMixture(std::move(gaussians));
}

}  // namespace handtrack
