// Mirror images in the camera frame's x (x -> -x): how the benchmark makes a left hand from
// its subjects, which are built as right hands. Mirroring every primitive of a scene is
// exact: the mirrored scene's ray through (-x, y, z) meets it at the same distance as the
// original's ray through (x, y, z), so a left-hand frame is rendered, not resampled.
#pragma once

#include <Eigen/Core>

#include "datasets/synth/surface_renderer.h"

namespace handtrack::datasets {

Eigen::Vector3d MirrorX(const Eigen::Vector3d& point_in_camera);

// Every capsule, box and the wall normal mirrored (a box's frame keeps a proper rotation:
// M R M with M = diag(-1, 1, 1); a box is symmetric about its own axes).
SurfaceScene MirrorX(const SurfaceScene& scene);

}  // namespace handtrack::datasets
