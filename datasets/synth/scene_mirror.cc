#include "datasets/synth/scene_mirror.h"

namespace handtrack::datasets {

Eigen::Vector3d MirrorX(const Eigen::Vector3d& p) { return {-p.x(), p.y(), p.z()}; }

SurfaceScene MirrorX(const SurfaceScene& scene) {
  SurfaceScene out = scene;
  for (TaperedCapsule& c : out.capsules) c.a = MirrorX(c.a), c.b = MirrorX(c.b);
  for (RoundedBox& b : out.boxes) {
    // M R M: row 0 and column 0 negated (R00 twice), sign flips only, no rounding.
    b.camera_from_box.linear().row(0) *= -1;
    b.camera_from_box.linear().col(0) *= -1;
    b.camera_from_box.translation() = MirrorX(b.camera_from_box.translation());
  }
  out.wall_normal = MirrorX(scene.wall_normal);
  return out;
}

}  // namespace handtrack::datasets
