#include "datasets/nyu_label.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "datasets/data_error.h"

namespace handtrack::datasets {

NyuJointsUvd ReadNyuJointsUvd(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw DataError(fmt::format("{}: NYU joint file does not exist", file.string()));
  }
  std::ifstream in(file);
  if (!in) throw DataError(fmt::format("{}: cannot open for reading", file.string()));
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    double value = 0;
    const char* end = token.data() + token.size();
    const auto [ptr, err] = std::from_chars(token.data(), end, value);
    if (err != std::errc() || ptr != end) {
      throw DataError(fmt::format("{}: cannot parse \"{}\" as a number (value {})", file.string(),
                                  token, values.size() + 1));
    }
    if (!std::isfinite(value)) {
      throw DataError(fmt::format("{}: value {} (\"{}\") is not finite", file.string(),
                                  values.size() + 1, token));
    }
    values.push_back(value);
  }
  if (values.size() != 3 * kNyuJoints) {
    throw DataError(fmt::format("{}: expected {} numbers (u v d for {} joints), got {}",
                                file.string(), 3 * kNyuJoints, kNyuJoints, values.size()));
  }
  NyuJointsUvd joints;
  for (int j = 0; j < kNyuJoints; ++j) {
    joints[j] = {values[3 * j], values[3 * j + 1], values[3 * j + 2]};
    if (joints[j].z() <= 0) {
      throw DataError(fmt::format("{}: joint {} has depth {} mm (must be > 0)", file.string(), j,
                                  joints[j].z()));
    }
  }
  return joints;
}

std::array<Eigen::Vector3d, kNyuJoints> NyuJointsInCamera(const NyuJointsUvd& uvd,
                                                          const CameraIntrinsics& camera) {
  std::array<Eigen::Vector3d, kNyuJoints> points;
  for (int j = 0; j < kNyuJoints; ++j)
    points[j] = camera.Unproject(uvd[j].x(), uvd[j].y(), uvd[j].z());
  return points;
}

}  // namespace handtrack::datasets
