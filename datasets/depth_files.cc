#include "datasets/depth_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <map>
#include <optional>
#include <system_error>

#include "datasets/data_error.h"

namespace handtrack::datasets {
namespace fs = std::filesystem;

namespace {

// The last run of digits in the file's stem, e.g. 10 for "depth_10.png".
std::optional<long long> LastNumberInName(const fs::path& file) {
  const std::string stem = file.stem().string();
  size_t end = stem.size();
  while (end > 0 && !std::isdigit(static_cast<unsigned char>(stem[end - 1]))) --end;
  if (end == 0) return std::nullopt;
  size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
  long long value = 0;
  const auto [ptr, ec] = std::from_chars(stem.data() + begin, stem.data() + end, value);
  if (ec != std::errc()) return std::nullopt;  // too many digits
  return value;
}

bool HasPngExtension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png";
}

}  // namespace

std::vector<fs::path> ListDepthFiles(const fs::path& depth_dir, const std::string& sequence,
                                     std::vector<std::string>& warnings) {
  std::error_code ec;
  if (!fs::is_directory(depth_dir, ec)) {
    throw DataError(
        fmt::format("sequence {}: depth folder {} does not exist", sequence, depth_dir.string()));
  }
  std::map<long long, fs::path> by_number;
  fs::directory_iterator it(depth_dir, ec);
  if (ec) {
    throw DataError(
        fmt::format("sequence {}: cannot list {}: {}", sequence, depth_dir.string(), ec.message()));
  }
  for (const fs::directory_entry& entry : it) {
    if (!entry.is_regular_file(ec) || !HasPngExtension(entry.path())) continue;
    const std::optional<long long> number = LastNumberInName(entry.path());
    if (!number) {
      throw DataError(fmt::format("sequence {}: depth file {} has no frame number in its name",
                                  sequence, entry.path().string()));
    }
    const auto [existing, inserted] = by_number.emplace(*number, entry.path());
    if (!inserted) {
      throw DataError(fmt::format("sequence {}: depth files {} and {} both have frame number {}",
                                  sequence, existing->second.string(), entry.path().string(),
                                  *number));
    }
  }
  if (by_number.empty()) {
    throw DataError(fmt::format("sequence {}: no depth PNGs in {}", sequence, depth_dir.string()));
  }

  std::vector<fs::path> files;
  std::vector<long long> missing;
  long long missing_count = 0;
  long long previous = by_number.begin()->first;
  for (const auto& [number, path] : by_number) {
    // Counted, not enumerated: "depth_0.png" beside "depth_99999999999.png" is one gap.
    if (number > previous + 1) missing_count += number - previous - 1;
    for (long long m = previous + 1; m < number && missing.size() < 10; ++m) {
      missing.push_back(m);  // keep the message short
    }
    previous = number;
    files.push_back(path);
  }
  if (missing_count > 0) {
    warnings.push_back(fmt::format(
        "sequence {}: {} frame number(s) missing in {}: {}{}; frames are taken in sorted order",
        sequence, missing_count, depth_dir.string(), fmt::join(missing, ", "),
        missing_count > static_cast<long long>(missing.size()) ? ", ..." : ""));
  }
  return files;
}

bool HasDepthPngs(const fs::path& dir) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) return false;
  for (const fs::directory_entry& entry : it) {
    if (entry.is_regular_file(ec) && HasPngExtension(entry.path())) return true;
  }
  return false;
}

}  // namespace handtrack::datasets
