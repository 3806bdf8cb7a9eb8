// Single real depth frames from various sensors, for robustness checks (not sequences:
// each frame is tracked on its own, from the rest-pose initialisation). Layout:
//
//   <root>/<sensor>/camera.json               intrinsics and depth format (ReadCameraFile)
//   <root>/<sensor>/tracker.json              optional: tracker config keys for this
//                                             sensor's scenes (e.g. its depth range)
//   <root>/<sensor>/<frame>/depth.png         the depth frame
//   <root>/<sensor>/<frame>/mask.png          optional: 8-bit hand mask, nonzero = hand
//   <root>/<sensor>/<frame>/joints_uvd.txt    optional: NYU 14-joint label (nyu_label.h)
//   <root>/<sensor>/<frame>/facing.txt        optional: "palm" or "back", the side of the
//                                             hand that faces the camera
//
// Sensors are the sub-folders of root that hold a camera.json, frames the sub-folders of
// a sensor that hold a depth.png, both sorted by name. Masks and labels are for scoring
// only; the tracker never sees them. Errors throw DataError naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "datasets/camera_file.h"
#include "datasets/data_error.h"
#include "datasets/nyu_label.h"
#include "tracker/depth_image.h"

namespace handtrack::datasets {

struct RealFrame {
  std::string name;  // the frame folder's name
  std::filesystem::path dir;
  DepthImage depth;
  std::vector<uint8_t> mask;  // row-major, 1 = hand; empty when there is no mask.png
  std::optional<NyuJointsUvd> nyu_joints;
  std::optional<bool> palm_faces_camera;  // facing.txt: "palm" true, "back" false
};

struct RealSensor {
  std::string name;  // the sensor folder's name
  std::filesystem::path dir;
  CameraFile camera;
  std::optional<std::filesystem::path> tracker_config;  // tracker.json when present
  std::vector<RealFrame> frames;
};

// Reads an 8-bit single-channel mask PNG of the camera's size; 1 where nonzero.
std::vector<uint8_t> ReadMaskPng(const std::filesystem::path& file, const CameraIntrinsics& camera);

// Reads facing.txt: its one word, "palm" (true) or "back" (false); anything else throws
// DataError naming the file.
bool ReadPalmFacesCamera(const std::filesystem::path& file);

// Every sensor under root with its frames. Throws when root has no sensor folder or a
// sensor no frame.
std::vector<RealSensor> ReadRealFrames(const std::filesystem::path& root);

}  // namespace handtrack::datasets
