#include "eval/frame_drawing.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "tracker/hand_model.h"

namespace handtrack::eval {
namespace {

cv::Scalar Colour(int k) {
  const cv::Vec3b& c = kDrawingColours[k];
  return cv::Scalar(c[0], c[1], c[2]);
}

// A hand's model (its Gaussians' 1-sigma circles), its fingertips (dots) and the true ones
// (crosses) on `tile`.
void DrawHand(cv::Mat& tile, const CameraIntrinsics& camera, double scale, int line,
              const std::optional<ModelPose>& pose,
              const std::array<std::optional<Eigen::Vector2d>, 5>& tips_px,
              const std::array<std::optional<Eigen::Vector2d>, 5>& true_tips_px) {
  if (pose) {
    const HandModel model = MakeHandModel(pose->scales);
    const std::vector<Eigen::Vector3d> centres =
        GaussianCentres(model, ForwardKinematics(model.shape, pose->theta));
    for (size_t j = 0; j < centres.size(); ++j) {
      const auto uv = camera.Project(centres[j]);
      if (!uv) continue;
      const double r = model.gaussians[j].sigma_mm * camera.MeanFocal() / centres[j].z() * scale;
      const int finger = model.gaussians[j].finger;
      const cv::Scalar colour = finger < 0 ? cv::Scalar(255, 255, 255) : Colour(finger);
      cv::circle(tile, cv::Point2d(uv->x() * scale, uv->y() * scale), std::max(1, int(r + 0.5)),
                 colour, 1, line);
    }
  }
  for (int f = 0; f < kNumFingers; ++f) {
    if (!tips_px[f]) continue;
    const cv::Point2d p(tips_px[f]->x() * scale, tips_px[f]->y() * scale);
    cv::circle(tile, p, 4, Colour(f), cv::FILLED, line);
  }
  for (int f = 0; f < kNumFingers; ++f) {
    if (!true_tips_px[f]) continue;
    const cv::Point2d p(true_tips_px[f]->x() * scale, true_tips_px[f]->y() * scale);
    // 8-connected either way: the crosses of the real-frames figures have always been.
    cv::drawMarker(tile, p, Colour(f), cv::MARKER_CROSS, 10, 2, cv::LINE_8);
  }
}

}  // namespace

cv::Mat DrawFrame(const FrameDrawing& d, const CameraIntrinsics& camera, double scale,
                  bool antialiased) {
  const int line = antialiased ? cv::LINE_AA : cv::LINE_8;
  const DepthImage& depth = *d.depth;
  // Depth in grey: near (white) to far + 300 mm (black) so that the background shows.
  const double near = d.near_mm, far = d.far_mm + 300;
  cv::Mat grey(camera.height, camera.width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const double z = depth.at(u, v);
      if (z <= 0) continue;
      const double t = std::clamp((z - near) / (far - near), 0.0, 1.0);
      const auto g = static_cast<uint8_t>(40 + 215 * (1 - t));
      grey.at<cv::Vec3b>(v, u) = {g, g, g};
    }
  }
  cv::Mat tile;
  cv::resize(grey, tile, cv::Size(), scale, scale, cv::INTER_NEAREST);
  if (d.mask && !d.mask->empty()) {
    cv::Mat mask(camera.height, camera.width, CV_8UC1, const_cast<uint8_t*>(d.mask->data()));
    cv::Mat big;
    cv::resize(mask, big, tile.size(), 0, 0, cv::INTER_NEAREST);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(big, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    cv::drawContours(tile, contours, -1, Colour(5), 1, line);
  }
  DrawHand(tile, camera, scale, line, d.model, d.tips_px, d.true_tips_px);
  if (d.second_hand) {
    DrawHand(tile, camera, scale, line, d.second_hand->model, d.second_hand->tips_px,
             d.second_hand->true_tips_px);
  }
  if (!d.caption.empty()) {
    cv::putText(tile, d.caption, cv::Point(6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(255, 255, 255), 1, line);
  }
  return tile;
}

cv::Mat TileSheet(const std::vector<cv::Mat>& tiles, int columns) {
  if (tiles.empty()) return cv::Mat();
  columns = std::max(1, std::min(columns, static_cast<int>(tiles.size())));
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  cv::Mat sheet(rows * tiles[0].rows, columns * tiles[0].cols, CV_8UC3, cv::Scalar(0, 0, 0));
  for (size_t i = 0; i < tiles.size(); ++i) {
    const int r = static_cast<int>(i) / columns, c = static_cast<int>(i) % columns;
    tiles[i].copyTo(
        sheet(cv::Rect(c * tiles[i].cols, r * tiles[i].rows, tiles[i].cols, tiles[i].rows)));
  }
  return sheet;
}

std::array<std::optional<Eigen::Vector2d>, 5> ProjectTips(const Fingertips& tips_in_camera,
                                                          const CameraIntrinsics& camera) {
  std::array<std::optional<Eigen::Vector2d>, 5> px;
  for (int f = 0; f < 5; ++f) px[f] = camera.Project(tips_in_camera[f]);
  return px;
}

}  // namespace handtrack::eval
