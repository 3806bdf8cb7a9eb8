#include "eval/real_frames_figure.h"

#include <fmt/format.h>

#include <algorithm>

#include "datasets/png_io.h"
#include "eval/frame_drawing.h"

namespace handtrack::eval {
namespace {

cv::Mat Tile(const datasets::RealFrame& frame, const RealFrameScore& score,
             const CameraIntrinsics& camera, int tile_width) {
  FrameDrawing d;
  d.depth = &frame.depth;
  d.near_mm = score.near_mm, d.far_mm = score.far_mm;
  d.mask = &frame.mask;
  d.model = ModelPose{score.theta, score.scales};
  for (int f = 0; f < kNumFingers; ++f) d.tips_px[f] = score.tips_px[f];
  if (score.nyu) {  // the label's fingertips as crosses
    const auto label = *frame.nyu_joints;
    for (int f = 0; f < kNumFingers; ++f)
      d.true_tips_px[f] = label[datasets::kNyuFingertipJoint[f]].head<2>();
  }
  d.caption = fmt::format("{}/{}", score.sensor, score.frame);
  if (score.mask_iou) d.caption += fmt::format("  IoU {:.2f}", *score.mask_iou);
  if (score.nyu) d.caption += fmt::format("  tip err {:.0f} mm", score.nyu->mean_error_mm);
  if (score.lost) d.caption += "  LOST";
  return DrawFrame(d, camera, static_cast<double>(tile_width) / camera.width);
}

}  // namespace

void WriteRealFramesFigure(const std::filesystem::path& file, const datasets::RealSensor& sensor,
                           const std::vector<RealFrameScore>& scores, int columns, int tile_width) {
  const CameraIntrinsics& camera = sensor.camera.camera;
  std::vector<cv::Mat> tiles;
  for (const datasets::RealFrame& frame : sensor.frames) {
    const auto it = std::find_if(scores.begin(), scores.end(), [&](const RealFrameScore& s) {
      return s.sensor == sensor.name && s.frame == frame.name;
    });
    if (it != scores.end()) tiles.push_back(Tile(frame, *it, camera, tile_width));
  }
  if (tiles.empty()) return;
  const cv::Mat sheet = TileSheet(tiles, columns);
  datasets::WriteBgrPng(file, sheet.cols, sheet.rows, sheet.ptr<uint8_t>(), sheet.step);
}

}  // namespace handtrack::eval
