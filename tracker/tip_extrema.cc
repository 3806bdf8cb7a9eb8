#include "tracker/tip_extrema.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

namespace handtrack {
namespace {

// The graph in compressed rows: node i's links are to[first[i]..first[i + 1]), as long as mm.
struct Graph {
  std::vector<int> first, to;
  std::vector<double> mm;
};

Graph TouchingCells(const ImageMixture& image) {
  const int n = static_cast<int>(image.gaussians.size());
  Graph g;
  g.first.assign(n + 1, 0);
  if (n == 0) return g;
  const Eigen::ArrayXd half_side = (0.5 * image.sigma2_px2).sqrt();  // side / 2 = sigma / sqrt 2
  // A grid over the Gaussians' box, its cells as wide as the widest leaf (so that touching
  // leaves lie in the same or neighbouring cells); cell c holds order[start[c]..start[c+1]).
  const double cell_px = std::max(1.0, 2 * half_side.maxCoeff());
  const double u0 = image.u_px.minCoeff(), v0 = image.v_px.minCoeff();
  const int cols = static_cast<int>((image.u_px.maxCoeff() - u0) / cell_px) + 1;
  const int rows = static_cast<int>((image.v_px.maxCoeff() - v0) / cell_px) + 1;
  std::vector<int> cell(n), start(static_cast<size_t>(cols) * rows + 1, 0), order(n);
  for (int i = 0; i < n; ++i) {
    cell[i] = static_cast<int>((image.v_px[i] - v0) / cell_px) * cols +
              static_cast<int>((image.u_px[i] - u0) / cell_px);
    ++start[cell[i] + 1];
  }
  for (size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<int> fill(start.begin(), start.end() - 1), position(n);
  for (int i = 0; i < n; ++i) position[i] = fill[cell[i]], order[fill[cell[i]]++] = i;
  struct Edge {
    int a, b;
    double mm;
  };
  std::vector<Edge> edges;
  edges.reserve(6 * static_cast<size_t>(n));
  const double *u = image.u_px.data(), *v = image.v_px.data(), *d = image.depth_mm.data();
  auto link = [&](int i, int j) {
    const double reach = half_side[i] + half_side[j] + 1e-6;
    if (std::abs(u[i] - u[j]) > reach || std::abs(v[i] - v[j]) > reach ||
        std::abs(d[i] - d[j]) >= kLinkDepthMm)
      return;
    edges.push_back(
        {i, j, (image.gaussians[i].point_in_camera - image.gaussians[j].point_in_camera).norm()});
  };
  // Each pair once: those after i in its cell and the next one of its row, and those in the
  // three cells below.
  for (int i = 0; i < n; ++i) {
    const int cu = cell[i] % cols, cv = cell[i] / cols;
    for (int k = position[i] + 1; k < start[cv * cols + std::min(cu + 1, cols - 1) + 1]; ++k)
      link(i, order[k]);
    if (cv + 1 < rows) {
      const int row = (cv + 1) * cols;
      for (int k = start[row + std::max(cu - 1, 0)];
           k < start[row + std::min(cu + 1, cols - 1) + 1]; ++k)
        link(i, order[k]);
    }
  }
  for (const Edge& e : edges) ++g.first[e.a + 1], ++g.first[e.b + 1];
  for (int i = 0; i < n; ++i) g.first[i + 1] += g.first[i];
  g.to.resize(2 * edges.size()), g.mm.resize(2 * edges.size());
  std::vector<int> next(g.first.begin(), g.first.end() - 1);
  for (const Edge& e : edges) {
    g.to[next[e.a]] = e.b, g.mm[next[e.a]++] = e.mm;
    g.to[next[e.b]] = e.a, g.mm[next[e.b]++] = e.mm;
  }
  return g;
}

// Lowers `dist` by the paths from `source` (dist[source] = 0).
void Relax(const Graph& g, int source, std::vector<double>& dist,
           std::vector<std::pair<double, int>>& heap) {
  const auto later = [](const auto& x, const auto& y) { return x.first > y.first; };
  heap.clear();
  dist[source] = 0;
  heap.push_back({0, source});
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const auto [at, i] = heap.back();
    heap.pop_back();
    if (at > dist[i]) continue;
    for (int k = g.first[i]; k < g.first[i + 1]; ++k) {
      const double through = at + g.mm[k];
      if (through < dist[g.to[k]]) {
        dist[g.to[k]] = through;
        heap.push_back({through, g.to[k]});
        std::push_heap(heap.begin(), heap.end(), later);
      }
    }
  }
}

}  // namespace

std::vector<TipExtremum> GeodesicExtrema(const ImageMixture& image,
                                         const Eigen::Vector3d& source_in_camera,
                                         const Eigen::Vector3d& towards_fingers, int count,
                                         double min_geodesic_mm) {
  std::vector<TipExtremum> extrema;
  const int n = static_cast<int>(image.gaussians.size());
  if (n == 0 || count <= 0) return extrema;
  int source = 0;
  for (int i = 1; i < n; ++i)
    if ((image.gaussians[i].point_in_camera - source_in_camera).squaredNorm() <
        (image.gaussians[source].point_in_camera - source_in_camera).squaredNorm())
      source = i;
  const Graph graph = TouchingCells(image);
  constexpr double kUnreached = std::numeric_limits<double>::infinity();
  std::vector<double> dist(n, kUnreached);
  std::vector<std::pair<double, int>> heap;
  Relax(graph, source, dist, heap);
  const Eigen::Vector3d& from = image.gaussians[source].point_in_camera;
  // The wrist's side may hold extrema too (where the forearm was cut): passed over, at most
  // `count` of them.
  for (int round = 0; round < 2 * count && static_cast<int>(extrema.size()) < count; ++round) {
    int far = -1;
    for (int i = 0; i < n; ++i)
      if (dist[i] < kUnreached && (far < 0 || dist[i] > dist[far])) far = i;
    if (far < 0 || dist[far] < min_geodesic_mm) break;
    const Eigen::Vector3d& p = image.gaussians[far].point_in_camera;
    if ((p - from).dot(towards_fingers) > 0) extrema.push_back({p, dist[far]});
    Relax(graph, far, dist, heap);
  }
  return extrema;
}

}  // namespace handtrack
