// The five fingertip positions: what every method gives per frame and what the metric
// scores. Apart from metrics.h so that the method interface does not include the labels.
#pragma once

#include <Eigen/Core>
#include <array>

namespace handtrack::eval {

using Fingertips = std::array<Eigen::Vector3d, 5>;  // thumb .. little, camera frame, mm

}  // namespace handtrack::eval
