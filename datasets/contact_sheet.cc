#include "datasets/contact_sheet.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "datasets/data_error.h"
#include "datasets/png_io.h"

namespace handtrack::datasets {
namespace {

// One colour per point: thumb, index, middle, ring, little, palm (BGR).
const cv::Scalar kPointColours[6] = {{0, 0, 255},   {0, 200, 255}, {0, 255, 0},
                                     {255, 200, 0}, {255, 0, 200}, {255, 255, 255}};

cv::Mat RenderTile(const ContactTile& tile, double near_mm, double far_mm) {
  cv::Mat img(tile.depth.height, tile.depth.width, CV_8UC3);
  for (int v = 0; v < tile.depth.height; ++v) {
    for (int u = 0; u < tile.depth.width; ++u) {
      const float d = tile.depth.at(u, v);
      if (d <= 0) {
        img.at<cv::Vec3b>(v, u) = {20, 20, 90};
        continue;
      }
      const double t = std::clamp((far_mm - d) / (far_mm - near_mm), 0.0, 1.0);
      const auto g = static_cast<uchar>(std::lround(30 + 225 * t));
      img.at<cv::Vec3b>(v, u) = {g, g, g};
    }
  }
  for (size_t i = 0; i < tile.points.size(); ++i) {
    const cv::Point p(static_cast<int>(std::lround(tile.points[i].x())),
                      static_cast<int>(std::lround(tile.points[i].y())));
    cv::circle(img, p, 3, kPointColours[i % 6], 1, cv::LINE_AA);
  }
  cv::putText(img, tile.caption, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 255, 255}, 1,
              cv::LINE_AA);
  return img;
}

}  // namespace

void WriteContactSheet(const std::filesystem::path& file, const std::vector<ContactTile>& tiles,
                       int columns, double near_mm, double far_mm) {
  if (tiles.empty())
    throw DataError(fmt::format("{}: no frames for the contact sheet", file.string()));
  std::vector<cv::Mat> rendered;
  for (const ContactTile& t : tiles) rendered.push_back(RenderTile(t, near_mm, far_mm));
  const int cols = std::min<int>(columns, static_cast<int>(rendered.size()));
  const int rows = (static_cast<int>(rendered.size()) + cols - 1) / cols;
  const int tw = rendered[0].cols, th = rendered[0].rows;
  cv::Mat sheet(rows * th, cols * tw, CV_8UC3, cv::Scalar(0, 0, 0));
  for (size_t i = 0; i < rendered.size(); ++i) {
    cv::Mat tile;
    cv::resize(rendered[i], tile, cv::Size(tw, th));
    tile.copyTo(
        sheet(cv::Rect(static_cast<int>(i % cols) * tw, static_cast<int>(i / cols) * th, tw, th)));
  }
  WriteBgrPng(file, sheet.cols, sheet.rows, sheet.ptr<uint8_t>(), sheet.step);
}

}  // namespace handtrack::datasets
