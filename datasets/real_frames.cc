#include "datasets/real_frames.h"

#include <fmt/format.h>

#include <algorithm>
#include <span>
#include <sstream>

#include "datasets/depth_png.h"
#include "datasets/file_io.h"
#include "datasets/png_io.h"

namespace handtrack::datasets {
namespace fs = std::filesystem;

namespace {

// Sub-folders of dir that contain `marker`, sorted by name.
std::vector<fs::path> FoldersWith(const fs::path& dir, const char* marker) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) throw DataError(fmt::format("cannot list {}: {}", dir.string(), ec.message()));
  std::vector<fs::path> found;
  for (const fs::directory_entry& entry : it) {
    if (entry.is_directory(ec) && fs::is_regular_file(entry.path() / marker, ec)) {
      found.push_back(entry.path());
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

bool ReadPalmFacesCamera(const fs::path& file) {
  std::istringstream in(ReadWholeFile(file));
  std::string word, extra;
  if (!(in >> word) || (in >> extra) || (word != "palm" && word != "back")) {
    throw DataError(
        fmt::format("{}: expected one word, \"palm\" or \"back\" (the side of the "
                    "hand that faces the camera)",
                    file.string()));
  }
  return word == "palm";
}

std::vector<uint8_t> ReadMaskPng(const fs::path& file, const CameraIntrinsics& camera) {
  const std::string bytes = ReadWholeFile(file);
  const PngImage image = DecodePng(
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()),
      file.string());
  if (image.bit_depth != 8 || image.channels != 1) {
    throw DataError(fmt::format("{}: expected an 8-bit single-channel mask, got {}", file.string(),
                                image.Describe()));
  }
  if (image.width != camera.width || image.height != camera.height) {
    throw DataError(fmt::format("{}: mask is {}x{} but the camera is {}x{}", file.string(),
                                image.width, image.height, camera.width, camera.height));
  }
  std::vector<uint8_t> mask(image.samples.size());
  for (size_t i = 0; i < mask.size(); ++i) mask[i] = image.samples[i] != 0;
  return mask;
}

std::vector<RealSensor> ReadRealFrames(const fs::path& root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    throw DataError(
        fmt::format("real frames root {} does not exist or is not a directory", root.string()));
  }
  std::vector<RealSensor> sensors;
  for (const fs::path& dir : FoldersWith(root, "camera.json")) {
    RealSensor sensor;
    sensor.name = dir.filename().string();
    sensor.dir = dir;
    sensor.camera = ReadCameraFile(dir / "camera.json");
    if (fs::is_regular_file(dir / "tracker.json", ec)) sensor.tracker_config = dir / "tracker.json";
    for (const fs::path& frame_dir : FoldersWith(dir, "depth.png")) {
      RealFrame frame;
      frame.name = frame_dir.filename().string();
      frame.dir = frame_dir;
      frame.depth =
          ReadDepthPng(frame_dir / "depth.png", sensor.camera.camera, sensor.camera.depth);
      if (fs::exists(frame_dir / "mask.png", ec)) {
        frame.mask = ReadMaskPng(frame_dir / "mask.png", sensor.camera.camera);
      }
      if (fs::exists(frame_dir / "joints_uvd.txt", ec)) {
        frame.nyu_joints = ReadNyuJointsUvd(frame_dir / "joints_uvd.txt");
      }
      if (fs::exists(frame_dir / "facing.txt", ec)) {
        frame.palm_faces_camera = ReadPalmFacesCamera(frame_dir / "facing.txt");
      }
      sensor.frames.push_back(std::move(frame));
    }
    if (sensor.frames.empty()) {
      throw DataError(
          fmt::format("sensor folder {}: no frame folder with a depth.png", dir.string()));
    }
    sensors.push_back(std::move(sensor));
  }
  if (sensors.empty()) {
    throw DataError(
        fmt::format("real frames root {}: no sensor folder with a camera.json", root.string()));
  }
  return sensors;
}

}  // namespace handtrack::datasets
