// Dexter 1's label text files (the layout: dexter_reader.h):
//
//   Pos3D.txt   per frame 6 lines "x, y, z" (mm), then a blank line
//   Pos2D.txt   per frame 6 lines "u, v" (pixels), then a blank line
//
// Label point order: thumb, index, middle, ring, little fingertip, palm centre.
// A coordinate of 3.2001e7 marks a marker that was not annotated: kept as invalid.
// Every function here throws DataError on bad input, with a message naming the file (or
// source), the frame or line and the problem.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/data_error.h"

namespace handtrack::datasets {

inline constexpr int kNumLabelPoints = 6;  // 5 fingertips (thumb..little), palm centre
inline constexpr int kPalmPoint = 5;
inline constexpr double kMissingMarker = 3.2001e7;

template <int D>
std::array<Eigen::Matrix<double, D, 1>, kNumLabelPoints> ZeroPoints() {
  std::array<Eigen::Matrix<double, D, 1>, kNumLabelPoints> p;
  for (auto& x : p) x.setZero();
  return p;
}

struct LabelFrame {
  std::array<Eigen::Vector3d, kNumLabelPoints> point_mm = ZeroPoints<3>();
  std::array<bool, kNumLabelPoints> valid{};
};

struct Label2dFrame {
  std::array<Eigen::Vector2d, kNumLabelPoints> uv = ZeroPoints<2>();
  std::array<bool, kNumLabelPoints> valid{};
};

std::vector<LabelFrame> ReadPos3D(const std::filesystem::path& file);
std::vector<Label2dFrame> ReadPos2D(const std::filesystem::path& file);
// The same on text in memory (what ReadPos3D/ReadPos2D call after reading the file);
// `source_name` names the text in messages.
std::vector<LabelFrame> ParsePos3D(std::string_view text, const std::string& source_name);
std::vector<Label2dFrame> ParsePos2D(std::string_view text, const std::string& source_name);
// Invalid points are written as kMissingMarker, like the real files.
void WritePos3D(const std::filesystem::path& file, const std::vector<LabelFrame>& frames);
void WritePos2D(const std::filesystem::path& file, const std::vector<Label2dFrame>& frames);

}  // namespace handtrack::datasets
