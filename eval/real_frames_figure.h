// A figure per sensor for the real-frames report: each frame's depth in grey, the hand
// mask's outline in green (when there is one), the fitted model's Gaussians as their
// projected 1-sigma circles (palm white, fingers thumb..little red, orange, yellow, cyan,
// magenta), and the fingertips found as filled dots.
#pragma once

#include <filesystem>
#include <vector>

#include "datasets/real_frames.h"
#include "eval/real_frames.h"

namespace handtrack::eval {

// Draws the frames of `sensor` (scores matched by sensor and frame name) into `file`,
// `columns` tiles per row, each scaled to tile_width pixels.
void WriteRealFramesFigure(const std::filesystem::path& file, const datasets::RealSensor& sensor,
                           const std::vector<RealFrameScore>& scores, int columns = 4,
                           int tile_width = 400);

}  // namespace handtrack::eval
