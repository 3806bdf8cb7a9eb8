// camera.json: a dataset's (or sensor's) camera intrinsics and how its depth PNGs are
// stored. Every function here throws DataError on bad input, with a message naming the
// file, the key and the problem.
#pragma once

#include <filesystem>

#include "datasets/data_error.h"
#include "datasets/depth_format.h"
#include "tracker/depth_image.h"

namespace handtrack::datasets {

// A camera.json: the intrinsics and how its depth PNGs are stored.
struct CameraFile {
  CameraIntrinsics camera;
  DepthFormat depth;
};

// camera.json keys: "fx", "fy", "cx", "cy" (numbers), "width", "height" (integers), all
// required; optional "depth_unit_mm" (number > 0, default 1), "depth_encoding" ("u16",
// default, or "nyu_rgb"; depth_format.h) and "note" (a string, ignored: where the values
// come from). Any other key is an error, so that a misspelt depth unit cannot pass
// silently.
CameraFile ReadCameraFile(const std::filesystem::path& file);
CameraIntrinsics ReadCameraJson(const std::filesystem::path& file);  // ReadCameraFile().camera
// Writes the six intrinsics keys (the depth keys keep their defaults).
void WriteCameraJson(const std::filesystem::path& file, const CameraIntrinsics& camera);

// Camera of a dataset root: camera.json when present, else the Senz3D intrinsics (and
// 16-bit mm depth).
CameraFile ReadDatasetCameraFile(const std::filesystem::path& root);
CameraIntrinsics ReadDatasetCamera(const std::filesystem::path& root);

}  // namespace handtrack::datasets
