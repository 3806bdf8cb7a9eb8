// Helpers of the tests that read and write files: a fresh temporary folder per test,
// removed afterwards; reading a whole file; the message of an expected DataError; the
// small camera of the hand-made datasets.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "datasets/data_error.h"
#include "datasets/depth_png.h"
#include "tracker/depth_image.h"

namespace handtrack::testing_files {

// <temp>/<prefix>_<test name>_<random>, created now and removed with everything in it
// when the object goes.
class TempFolder {
 public:
  explicit TempFolder(const std::string& prefix) {
    const auto* test = testing::UnitTest::GetInstance()->current_test_info();
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            (prefix + "_" + (test ? test->name() : "") + "_" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Writes `bytes` to `file` (relative to the folder, or absolute), parents created.
  std::filesystem::path Write(const std::filesystem::path& file, const std::string& bytes) const {
    const std::filesystem::path target = path_ / file;  // an absolute `file` stays as it is
    std::filesystem::create_directories(target.parent_path());
    std::ofstream(target, std::ios::binary) << bytes;
    return target;
  }

 private:
  std::filesystem::path path_;
};

// `depth` (mm) written as a Dexter 1 depth PNG, rounded to whole mm.
inline void WriteDepthFrame(const std::filesystem::path& file, const DepthImage& depth) {
  std::vector<uint16_t> raw(depth.depth_mm.size());
  for (size_t p = 0; p < raw.size(); ++p)
    raw[p] = static_cast<uint16_t>(std::lround(depth.depth_mm[p]));
  datasets::WriteDepthPng(file, depth.width, depth.height, raw);
}

inline std::string ReadText(const std::filesystem::path& file) {
  std::stringstream s;
  s << std::ifstream(file, std::ios::binary).rdbuf();
  return s.str();
}

// Runs `fn`, expects a DataError and returns its message ("" when nothing was thrown).
template <typename Fn>
std::string DataErrorOf(Fn&& fn) {
  try {
    fn();
  } catch (const datasets::DataError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a DataError";
  return "";
}

// 32x24, f = 30 px, centred: big enough for a few valid pixels, small enough to write fast.
inline CameraIntrinsics TinyCamera() {
  CameraIntrinsics camera;
  camera.width = 32;
  camera.height = 24;
  camera.fx = camera.fy = 30;
  camera.cx = 16;
  camera.cy = 12;
  return camera;
}

}  // namespace handtrack::testing_files
