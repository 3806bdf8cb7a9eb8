// One depth frame drawn with what a method made of it: the depth in grey (near white to
// far + 300 mm black, so that the background shows), a mask's outline in green, the hand
// model's Gaussians as their projected 1-sigma circles (palm white, fingers thumb..little
// red, orange, yellow, cyan, magenta), the method's fingertips as filled dots, the true
// ones (when known) as crosses in the same colours, and a caption. Every picture of the
// project draws frames through here: the real-frames figures, the eval galleries and the
// animations (pictures.h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "eval/method.h"
#include "tracker/depth_image.h"

namespace handtrack::eval {

// A second hand drawn the same way as the first (two hands): its model, its fingertips and
// the true ones.
struct DrawnHand {
  std::optional<ModelPose> model;
  std::array<std::optional<Eigen::Vector2d>, 5> tips_px;       // thumb..little, pixels
  std::array<std::optional<Eigen::Vector2d>, 5> true_tips_px;  // thumb..little, pixels
};

struct FrameDrawing {
  const DepthImage* depth = nullptr;           // required
  double near_mm = 150, far_mm = 600;          // the grey ramp: the method's range cut
  const std::vector<uint8_t>* mask = nullptr;  // width x height, nonzero = hand; optional
  std::optional<ModelPose> model;
  std::array<std::optional<Eigen::Vector2d>, 5> tips_px;       // thumb..little, pixels
  std::array<std::optional<Eigen::Vector2d>, 5> true_tips_px;  // thumb..little, pixels
  std::optional<DrawnHand> second_hand;
  std::string caption;
};

// The frame at `scale` times the camera's size, BGR. antialiased = false draws with
// 8-connected lines and no blending, so that the picture holds only grey levels and the
// colours of kDrawingColours (what an indexed GIF frame needs, gif_writer.h).
cv::Mat DrawFrame(const FrameDrawing& drawing, const CameraIntrinsics& camera, double scale,
                  bool antialiased = true);

// The colours DrawFrame uses besides grey, BGR: the five fingers and the mask outline.
inline const std::array<cv::Vec3b, 6> kDrawingColours = {
    cv::Vec3b(60, 60, 255), cv::Vec3b(0, 160, 255), cv::Vec3b(0, 230, 230),
    cv::Vec3b(230, 230, 0), cv::Vec3b(230, 0, 230), cv::Vec3b(0, 200, 0)};

// Tiles of one size side by side, `columns` a row, on black.
cv::Mat TileSheet(const std::vector<cv::Mat>& tiles, int columns);

// Where each fingertip projects, nullopt when behind the camera.
std::array<std::optional<Eigen::Vector2d>, 5> ProjectTips(const Fingertips& tips_in_camera,
                                                          const CameraIntrinsics& camera);

}  // namespace handtrack::eval
