// Fingertip candidates found in the data alone: the geodesic extrema of the hand's surface
// (Plagemann et al. 2010), the points of the image mixture furthest along the surface from
// the palm. The image Gaussians are the graph's nodes; two are linked when their quadtree
// cells touch in the image and their depths differ by less than kLinkDepthMm, the link as
// long as the 3D distance of their centres. The first extremum is the node furthest from
// the source, each next one the furthest from the source and the extrema found so far.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tracker/preprocess.h"

namespace handtrack {

inline constexpr double kLinkDepthMm = 15;

struct TipExtremum {
  Eigen::Vector3d point_in_camera;  // mm
  double geodesic_mm;               // from the source and the extrema before it
};

// Up to `count` extrema, each at least min_geodesic_mm along the surface from the source
// (the image Gaussian nearest to source_in_camera) and from the extrema before it, and not
// behind the source: (point - source) . towards_fingers > 0 (the wrist's side is skipped,
// and the search goes on). Nodes the source does not reach are never extrema.
std::vector<TipExtremum> GeodesicExtrema(const ImageMixture& image,
                                         const Eigen::Vector3d& source_in_camera,
                                         const Eigen::Vector3d& towards_fingers, int count,
                                         double min_geodesic_mm);

}  // namespace handtrack
