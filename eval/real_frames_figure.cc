#include "eval/real_frames_figure.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "datasets/png_io.h"

namespace handtrack::eval {
namespace {

const cv::Scalar kFingerColour[kNumFingers] = {{60, 60, 255},  {0, 160, 255}, {0, 230, 230},
                                               {230, 230, 0},  {230, 0, 230}};  // BGR

cv::Mat Tile(const datasets::RealFrame& frame, const RealFrameScore& score,
             const CameraIntrinsics& camera, int tile_width) {
  const double scale = static_cast<double>(tile_width) / camera.width;
  // Depth in grey: near (white) to far + 300 mm (black) so that the background shows.
  const double near = score.near_mm, far = score.far_mm + 300;
  cv::Mat grey(camera.height, camera.width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const double d = frame.depth.at(u, v);
      if (d <= 0) continue;
      const double t = std::clamp((d - near) / (far - near), 0.0, 1.0);
      const auto g = static_cast<uint8_t>(40 + 215 * (1 - t));
      grey.at<cv::Vec3b>(v, u) = {g, g, g};
    }
  }
  cv::Mat tile;
  cv::resize(grey, tile, cv::Size(), scale, scale, cv::INTER_NEAREST);
  if (!frame.mask.empty()) {
    cv::Mat mask(camera.height, camera.width, CV_8UC1, const_cast<uint8_t*>(frame.mask.data()));
    cv::Mat big;
    cv::resize(mask, big, tile.size(), 0, 0, cv::INTER_NEAREST);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(big, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::drawContours(tile, contours, -1, cv::Scalar(0, 200, 0), 1, cv::LINE_AA);
  }
  const HandModel model = MakeHandModel(score.scales);
  const std::vector<Eigen::Vector3d> centres =
      GaussianCentres(model, ForwardKinematics(model.shape, score.theta));
  for (size_t j = 0; j < centres.size(); ++j) {
    const auto uv = camera.Project(centres[j]);
    if (!uv) continue;
    const double r = model.gaussians[j].sigma_mm * camera.MeanFocal() / centres[j].z() * scale;
    const int finger = model.gaussians[j].finger;
    const cv::Scalar colour = finger < 0 ? cv::Scalar(255, 255, 255) : kFingerColour[finger];
    cv::circle(tile, cv::Point2d(uv->x() * scale, uv->y() * scale), std::max(1, int(r + 0.5)),
               colour, 1, cv::LINE_AA);
  }
  for (int f = 0; f < kNumFingers; ++f) {
    const cv::Point2d p(score.tips_px[f].x() * scale, score.tips_px[f].y() * scale);
    cv::circle(tile, p, 4, kFingerColour[f], cv::FILLED, cv::LINE_AA);
  }
  if (score.nyu) {  // the label's fingertips as crosses
    const auto label = *frame.nyu_joints;
    for (int f = 0; f < kNumFingers; ++f) {
      const Eigen::Vector3d& uvd = label[datasets::kNyuFingertipJoint[f]];
      cv::drawMarker(tile, cv::Point2d(uvd.x() * scale, uvd.y() * scale), kFingerColour[f],
                     cv::MARKER_CROSS, 10, 2);
    }
  }
  std::string caption = fmt::format("{}/{}", score.sensor, score.frame);
  if (score.mask_iou) caption += fmt::format("  IoU {:.2f}", *score.mask_iou);
  if (score.nyu) caption += fmt::format("  tip err {:.0f} mm", score.nyu->mean_error_mm);
  if (score.lost) caption += "  LOST";
  cv::putText(tile, caption, cv::Point(6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return tile;
}

}  // namespace

void WriteRealFramesFigure(const std::filesystem::path& file, const datasets::RealSensor& sensor,
                           const std::vector<RealFrameScore>& scores, int columns,
                           int tile_width) {
  const CameraIntrinsics& camera = sensor.camera.camera;
  std::vector<cv::Mat> tiles;
  for (const datasets::RealFrame& frame : sensor.frames) {
    const auto it = std::find_if(scores.begin(), scores.end(), [&](const RealFrameScore& s) {
      return s.sensor == sensor.name && s.frame == frame.name;
    });
    if (it != scores.end()) tiles.push_back(Tile(frame, *it, camera, tile_width));
  }
  if (tiles.empty()) return;
  columns = std::max(1, std::min(columns, static_cast<int>(tiles.size())));
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  cv::Mat sheet(rows * tiles[0].rows, columns * tiles[0].cols, CV_8UC3, cv::Scalar(0, 0, 0));
  for (size_t i = 0; i < tiles.size(); ++i) {
    const int r = static_cast<int>(i) / columns, c = static_cast<int>(i) % columns;
    tiles[i].copyTo(sheet(cv::Rect(c * tiles[i].cols, r * tiles[i].rows, tiles[i].cols, tiles[i].rows)));
  }
  datasets::WriteBgrPng(file, sheet.cols, sheet.rows, sheet.ptr<uint8_t>(), sheet.step);
}

}  // namespace handtrack::eval
