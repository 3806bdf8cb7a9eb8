#include "datasets/synth/surface_renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace handtrack::datasets {
namespace {

// Bounding sphere of a primitive, for culling rays before sphere tracing.
struct Bound {
  Eigen::Vector3d centre;
  double radius;
};

// Entry and exit distances of a unit ray from the origin through a sphere.
bool RaySphere(const Eigen::Vector3d& dir, const Bound& s, double& t_in, double& t_out) {
  const double b = dir.dot(s.centre);
  const double c = s.centre.squaredNorm() - s.radius * s.radius;
  const double disc = b * b - c;
  if (disc < 0) return false;
  const double root = std::sqrt(disc);
  t_in = std::max(0.0, b - root);
  t_out = b + root;
  return t_out > 0;
}

// Sphere tracing of one convex primitive with an exact distance: converges in a few
// steps along rays that hit and leaves the bound quickly along rays that miss.
template <typename Shape>
double TraceConvex(const Shape& shape, const Eigen::Vector3d& dir, double t, double t_out) {
  constexpr double kHitMm = 1e-3;
  for (int i = 0; i < 96 && t <= t_out; ++i) {
    const double d = shape.SignedDistance(t * dir);
    if (d < kHitMm) return t;
    t += d;
  }
  return -1;
}

Bound BoundOf(const TaperedCapsule& c) {
  const Eigen::Vector3d mid = 0.5 * (c.a + c.b);
  return {mid, 0.5 * (c.b - c.a).norm() + std::max(c.ra, c.rb)};
}

Bound BoundOf(const RoundedBox& b) {
  return {b.camera_from_box.translation(), b.half_extent.norm() + b.rounding};
}

// Pixel range [lo, hi] along one image axis that rays through a bound can take: the
// sphere's tangents in the plane of that axis and z, where it is a disc of the same radius.
void PixelRange(double along, double z, double radius, double focal, double centre, int size,
                int& lo, int& hi) {
  const double rho = std::hypot(along, z);
  const double theta = std::atan2(along, z);
  lo = 0, hi = size - 1;
  if (rho <= radius) return;  // the camera inside the bound: anywhere
  const double alpha = std::asin(radius / rho);
  constexpr double kRightAngle = 1.5707963267948966;
  if (theta + alpha < kRightAngle)
    hi = static_cast<int>(
        std::min<double>(size - 1, std::ceil(centre + focal * std::tan(theta + alpha)) + 1));
  if (theta - alpha > -kRightAngle)
    lo = static_cast<int>(
        std::max<double>(0, std::floor(centre + focal * std::tan(theta - alpha)) - 1));
}

}  // namespace

double TaperedCapsule::SignedDistance(const Eigen::Vector3d& p) const {
  // In the plane through the axis: y along the axis from a, x the distance from it. The
  // surface is two spheres joined by the cone tangent to both; which of the three is
  // nearest depends on which side of the tangent-point normals p falls.
  const Eigen::Vector3d ab = b - a;
  const double len = ab.norm();
  if (len < 1e-9) return (p - a).norm() - std::max(ra, rb);
  const Eigen::Vector3d axis = ab / len;
  const Eigen::Vector3d ap = p - a;
  const double y = ap.dot(axis);
  const double x = (ap - y * axis).norm();
  const double sin_t = (ra - rb) / len;  // half-angle of the tangent cone
  if (std::abs(sin_t) >= 1) return (ra > rb ? ap.norm() - ra : (p - b).norm() - rb);
  const double cos_t = std::sqrt(1 - sin_t * sin_t);
  // Signed position along the cone's slant direction (cos_t, -sin_t)... measured via the
  // normal n = (cos_t, sin_t) in (x, y): points with (x, y).(-sin_t, cos_t) < 0 are
  // nearest to sphere a, those past the equivalent line at b nearest to sphere b.
  const double along = -x * sin_t + y * cos_t;
  if (along < 0) return std::hypot(x, y) - ra;
  if (along > len * cos_t) return std::hypot(x, y - len) - rb;
  return x * cos_t + y * sin_t - ra;
}

double RoundedBox::SignedDistance(const Eigen::Vector3d& p_in_camera) const {
  const Eigen::Vector3d q = (camera_from_box.inverse() * p_in_camera).cwiseAbs() - half_extent;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside - rounding;
}

SurfaceScene SubjectScene(const SubjectHand& subject, const PosedSubject& posed,
                          const Eigen::Vector3d& wall_normal, double wall_offset_mm,
                          bool with_forearm) {
  SurfaceScene scene;
  scene.wall_normal = wall_normal.normalized();
  scene.wall_offset_mm = wall_offset_mm;
  for (int d = 0; d < kDigits; ++d) {
    const SubjectHand::Digit& digit = subject.digits[d];
    for (int k = 0; k < kSegments; ++k) {
      const Eigen::Isometry3d& segment = posed.camera_from_segment[d][k];
      scene.capsules.push_back({segment.translation(),
                                segment * Eigen::Vector3d(digit.length_mm[k], 0, 0),
                                digit.radius_mm[k], digit.radius_mm[k + 1]});
    }
  }
  const Eigen::Isometry3d& wrist = posed.camera_from_wrist;
  if (with_forearm) {
    scene.capsules.push_back({wrist * subject.forearm_near_in_wrist_mm,
                              wrist * subject.forearm_far_in_wrist_mm,
                              subject.forearm_near_radius_mm, subject.forearm_far_radius_mm});
  }
  Eigen::Isometry3d camera_from_box = wrist;
  camera_from_box.translate(subject.palm_box_centre_in_wrist_mm);
  scene.boxes.push_back(
      {camera_from_box, subject.palm_box_half_extent_mm, subject.palm_box_rounding_mm});
  return scene;
}

namespace {

// The primitives' bounds, capsules first, computed once for all the rays of an image.
std::vector<Bound> BoundsOf(const SurfaceScene& scene) {
  std::vector<Bound> bounds;
  for (const TaperedCapsule& c : scene.capsules) bounds.push_back(BoundOf(c));
  for (const RoundedBox& b : scene.boxes) bounds.push_back(BoundOf(b));
  return bounds;
}

double CastRayWithBounds(const SurfaceScene& scene, const std::vector<Bound>& bounds,
                         const Eigen::Vector3d& dir, double max_range_mm) {
  double best = std::numeric_limits<double>::infinity();
  size_t k = 0;
  auto consider = [&](const auto& shape) {
    double t_in, t_out;
    if (!RaySphere(dir, bounds[k++], t_in, t_out) || t_in >= best) return;
    const double t = TraceConvex(shape, dir, t_in, std::min(t_out, best));
    if (t >= 0 && t < best) best = t;
  };
  for (const TaperedCapsule& c : scene.capsules) consider(c);
  for (const RoundedBox& b : scene.boxes) consider(b);
  const double denom = scene.wall_normal.dot(dir);
  if (denom > 1e-9) best = std::min(best, scene.wall_offset_mm / denom);
  return best <= max_range_mm ? best : -1.0;
}

}  // namespace

double CastRay(const SurfaceScene& scene, const Eigen::Vector3d& dir, double max_range_mm) {
  return CastRayWithBounds(scene, BoundsOf(scene), dir, max_range_mm);
}

DepthImage RenderDepth(const SurfaceScene& scene, const CameraIntrinsics& camera) {
  const std::vector<Bound> bounds = BoundsOf(scene);
  DepthImage image(camera.width, camera.height);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d dir = camera.Unproject(u, v, 1.0).normalized();
      const double t = CastRayWithBounds(scene, bounds, dir, kMaxRangeMm);
      if (t > 0) image.at(u, v) = static_cast<float>(t * dir.z());
    }
  }
  return image;
}

DepthImage RenderPrimitives(const SurfaceScene& scene, const CameraIntrinsics& camera) {
  SurfaceScene no_wall = scene;
  no_wall.wall_normal = Eigen::Vector3d::UnitZ();
  no_wall.wall_offset_mm = 1e9;  // beyond CastRay's range
  int u_lo = camera.width, u_hi = -1, v_lo = camera.height, v_hi = -1;
  auto cover = [&](const Bound& b) {
    int lo, hi;
    PixelRange(b.centre.x(), b.centre.z(), b.radius, camera.fx, camera.cx, camera.width, lo, hi);
    u_lo = std::min(u_lo, lo), u_hi = std::max(u_hi, hi);
    PixelRange(b.centre.y(), b.centre.z(), b.radius, camera.fy, camera.cy, camera.height, lo, hi);
    v_lo = std::min(v_lo, lo), v_hi = std::max(v_hi, hi);
  };
  const std::vector<Bound> bounds = BoundsOf(scene);
  for (const Bound& b : bounds) cover(b);
  DepthImage image(camera.width, camera.height);
  for (int v = v_lo; v <= v_hi; ++v) {
    for (int u = u_lo; u <= u_hi; ++u) {
      const Eigen::Vector3d dir = camera.Unproject(u, v, 1.0).normalized();
      const double t = CastRayWithBounds(no_wall, bounds, dir, kMaxRangeMm);
      if (t > 0) image.at(u, v) = static_cast<float>(t * dir.z());
    }
  }
  return image;
}

}  // namespace handtrack::datasets
