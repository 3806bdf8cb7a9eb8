#include "datasets/label_axes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

// Frame indices in messages are 0-based (the index into the given vectors).

namespace handtrack::datasets {
namespace {

// True when some valid depth pixel around (u, v) is within tolerance of z.
bool DepthAgrees(const DepthImage& depth, int u, int v, double z, double tolerance_mm) {
  for (int dv = -1; dv <= 1; ++dv) {
    for (int du = -1; du <= 1; ++du) {
      const int x = u + du;
      const int y = v + dv;
      if (x < 0 || y < 0 || x >= depth.width || y >= depth.height) continue;
      const float d = depth.at(x, y);
      if (d > 0.f && std::abs(d - z) < tolerance_mm) return true;
    }
  }
  return false;
}

}  // namespace

const char* LabelAxesName(LabelAxes axes) {
  switch (axes) {
    case LabelAxes::kAsIs:
      return "as-is";
    case LabelAxes::kNegateX:
      return "neg-x";
    case LabelAxes::kNegateY:
      return "neg-y";
    case LabelAxes::kNegateXY:
      return "neg-xy";
  }
  return "unknown";
}

std::optional<LabelAxes> ParseLabelAxes(const std::string& name) {
  for (LabelAxes axes :
       {LabelAxes::kAsIs, LabelAxes::kNegateX, LabelAxes::kNegateY, LabelAxes::kNegateXY}) {
    if (name == LabelAxesName(axes)) return axes;
  }
  return std::nullopt;
}

Eigen::Vector3d ApplyAxes(LabelAxes axes, const Eigen::Vector3d& point) {
  const bool negate_x = axes == LabelAxes::kNegateX || axes == LabelAxes::kNegateXY;
  const bool negate_y = axes == LabelAxes::kNegateY || axes == LabelAxes::kNegateXY;
  return {negate_x ? -point.x() : point.x(), negate_y ? -point.y() : point.y(), point.z()};
}

LabelFrame ApplyLabelAxes(LabelAxes axes, const LabelFrame& frame) {
  LabelFrame result = frame;
  for (int i = 0; i < kNumLabelPoints; ++i) {
    if (!result.valid[i]) continue;  // invalid points stay at zero
    result.point_mm[i] = ApplyAxes(axes, result.point_mm[i]);
  }
  return result;
}

namespace {

// Counts, per convention, the points of `labels` that agree with the depth.
void CountAgreeing(const std::vector<DepthImage>& depth, const std::vector<LabelFrame>& labels,
                   const CameraIntrinsics& camera, int max_frames, double tolerance_mm,
                   std::array<int, 4>& agreeing, int& points_tested) {
  size_t frames = std::min(depth.size(), labels.size());
  if (max_frames >= 0) frames = std::min(frames, static_cast<size_t>(max_frames));
  for (size_t f = 0; f < frames; ++f) {
    const DepthImage& image = depth[f];
    if (image.depth_mm.size() != static_cast<size_t>(image.width) * image.height) {
      throw DataError(fmt::format("axis check: frame {}: depth image is {}x{} but holds {} values",
                                  f, image.width, image.height, image.depth_mm.size()));
    }
    for (int i = 0; i < kNumLabelPoints; ++i) {
      if (!labels[f].valid[i] || !labels[f].point_mm[i].allFinite()) continue;
      ++points_tested;
      for (int c = 0; c < 4; ++c) {
        const Eigen::Vector3d p = ApplyLabelAxes(static_cast<LabelAxes>(c), labels[f]).point_mm[i];
        const std::optional<Eigen::Vector2d> pixel = camera.Project(p);
        if (!pixel || !pixel->allFinite()) continue;
        const double u = std::round(pixel->x());
        const double v = std::round(pixel->y());
        if (u < 0 || v < 0 || u >= image.width || v >= image.height) continue;
        if (DepthAgrees(image, static_cast<int>(u), static_cast<int>(v), p.z(), tolerance_mm)) {
          ++agreeing[c];
        }
      }
    }
  }
}

AxisCheck Decide(const std::array<int, 4>& agreeing, int points_tested) {
  AxisCheck check;
  check.points_tested = points_tested;
  if (check.points_tested == 0) return check;  // nothing to judge: agrees stays false

  for (int c = 0; c < 4; ++c) {
    check.agree_fraction[c] = static_cast<double>(agreeing[c]) / check.points_tested;
    // Strictly greater: ties go to the lower enum value.
    if (check.agree_fraction[c] > check.agree_fraction[static_cast<int>(check.chosen)]) {
      check.chosen = static_cast<LabelAxes>(c);
    }
  }
  check.agrees = check.agree_fraction[static_cast<int>(check.chosen)] >= 0.5;
  return check;
}

}  // namespace

AxisCheck CheckLabelAxes(const std::vector<DepthImage>& depth,
                         const std::vector<LabelFrame>& labels, const CameraIntrinsics& camera,
                         int max_frames, double tolerance_mm) {
  std::array<int, 4> agreeing{};
  int points_tested = 0;
  CountAgreeing(depth, labels, camera, max_frames, tolerance_mm, agreeing, points_tested);
  return Decide(agreeing, points_tested);
}

AxisCheck CheckLabelAxesOfHands(const std::vector<DepthImage>& depth,
                                const std::vector<const std::vector<LabelFrame>*>& hands,
                                const CameraIntrinsics& camera, int max_frames,
                                double tolerance_mm) {
  std::array<int, 4> agreeing{};
  int points_tested = 0;
  for (const std::vector<LabelFrame>* labels : hands)
    CountAgreeing(depth, *labels, camera, max_frames, tolerance_mm, agreeing, points_tested);
  return Decide(agreeing, points_tested);
}

}  // namespace handtrack::datasets
