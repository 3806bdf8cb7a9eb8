// A grid of depth frames with labelled points drawn on them, so that a person can check
// at a glance what a dataset looks like and where its ground truth sits.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "tracker/depth_image.h"

namespace handtrack::datasets {

struct ContactTile {
  DepthImage depth;                     // mm, 0 = none
  std::vector<Eigen::Vector2d> points;  // pixels; drawn in the order thumb..little, palm
  std::string caption;
};

// Depth is shown in grey from near_mm (white) to far_mm (black); no measurement is dark red.
void WriteContactSheet(const std::filesystem::path& file, const std::vector<ContactTile>& tiles,
                       int columns = 4, double near_mm = 150, double far_mm = 900);

}  // namespace handtrack::datasets
