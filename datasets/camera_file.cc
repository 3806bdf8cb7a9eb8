#include "datasets/camera_file.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <system_error>

#include "datasets/file_io.h"

namespace handtrack::datasets {
namespace fs = std::filesystem;

CameraFile ReadCameraFile(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw DataError(fmt::format("{}: cannot open camera file", file.string()));
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw DataError(fmt::format("{}: invalid JSON: {}", file.string(), e.what()));
  }
  if (!json.is_object()) throw DataError(fmt::format("{}: expected a JSON object", file.string()));

  static const char* const kKeys[] = {
      "fx", "fy", "cx", "cy", "width", "height", "note", "depth_unit_mm", "depth_encoding"};
  for (const auto& item : json.items()) {
    const std::string& key = item.key();  // (clang 14 cannot capture a structured binding)
    if (std::find_if(std::begin(kKeys), std::end(kKeys), [&](const char* k) { return key == k; }) ==
        std::end(kKeys)) {
      throw DataError(fmt::format(
          "{}: unknown key \"{}\" (known: fx, fy, cx, cy, width, height, depth_unit_mm, "
          "depth_encoding, note)",
          file.string(), key));
    }
  }
  auto get_number = [&](const char* key) {
    if (!json.contains(key))
      throw DataError(fmt::format("{}: missing key \"{}\"", file.string(), key));
    if (!json[key].is_number()) {
      throw DataError(fmt::format("{}: key \"{}\" must be a number, got {}", file.string(), key,
                                  json[key].dump()));
    }
    return json[key].get<double>();
  };
  auto get_int = [&](const char* key) {
    if (!json.contains(key))
      throw DataError(fmt::format("{}: missing key \"{}\"", file.string(), key));
    const nlohmann::json& value = json[key];
    if (!value.is_number_integer() ||
        (value.is_number_unsigned() && value.get<uint64_t>() > 1'000'000) ||
        (!value.is_number_unsigned() && std::abs(value.get<int64_t>()) > 1'000'000)) {
      throw DataError(fmt::format("{}: key \"{}\" must be an integer pixel count, got {}",
                                  file.string(), key, value.dump()));
    }
    return static_cast<int>(value.get<int64_t>());
  };

  CameraFile result;
  CameraIntrinsics& camera = result.camera;
  camera.fx = get_number("fx");
  camera.fy = get_number("fy");
  camera.cx = get_number("cx");
  camera.cy = get_number("cy");
  camera.width = get_int("width");
  camera.height = get_int("height");
  if (const auto problem = camera.Check()) {
    throw DataError(fmt::format("{}: invalid camera: {}", file.string(), *problem));
  }
  if (json.contains("note") && !json["note"].is_string()) {
    throw DataError(fmt::format("{}: key \"note\" must be a string, got {}", file.string(),
                                json["note"].dump()));
  }
  if (json.contains("depth_unit_mm")) {
    const double unit = get_number("depth_unit_mm");
    if (!std::isfinite(unit) || unit <= 0) {
      throw DataError(
          fmt::format("{}: key \"depth_unit_mm\" must be a positive number of millimetres, got {}",
                      file.string(), json["depth_unit_mm"].dump()));
    }
    result.depth.unit_mm = unit;
  }
  if (json.contains("depth_encoding")) {
    const nlohmann::json& value = json["depth_encoding"];
    const std::optional<DepthEncoding> encoding =
        value.is_string() ? ParseDepthEncoding(value.get<std::string>()) : std::nullopt;
    if (!encoding) {
      throw DataError(fmt::format("{}: key \"depth_encoding\" must be one of {}, got {}",
                                  file.string(), DepthEncodingNames(), value.dump()));
    }
    result.depth.encoding = *encoding;
  }
  return result;
}

CameraIntrinsics ReadCameraJson(const fs::path& file) { return ReadCameraFile(file).camera; }

void WriteCameraJson(const fs::path& file, const CameraIntrinsics& camera) {
  // Refuse to write what ReadCameraJson would reject.
  if (const auto problem = camera.Check()) {
    throw DataError(
        fmt::format("{}: refusing to write invalid camera: {}", file.string(), *problem));
  }
  const nlohmann::json json = {{"fx", camera.fx},       {"fy", camera.fy},
                               {"cx", camera.cx},       {"cy", camera.cy},
                               {"width", camera.width}, {"height", camera.height}};
  WriteFileAtomically(file, json.dump(2) + '\n');
}

CameraFile ReadDatasetCameraFile(const fs::path& root) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) {
    throw DataError(
        fmt::format("dataset root {} does not exist or is not a directory", root.string()));
  }
  const fs::path file = root / "camera.json";
  if (fs::exists(file, ec)) return ReadCameraFile(file);
  return {Senz3dIntrinsics(), DepthFormat{}};
}

CameraIntrinsics ReadDatasetCamera(const fs::path& root) {
  return ReadDatasetCameraFile(root).camera;
}

}  // namespace handtrack::datasets
