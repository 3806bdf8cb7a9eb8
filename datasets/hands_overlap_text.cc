#include "datasets/hands_overlap_text.h"

#include <fmt/format.h>

#include <charconv>
#include <system_error>

#include "datasets/file_io.h"

namespace handtrack::datasets {

std::vector<int> ParseHandsOverlap(std::string_view text, const std::string& source_name) {
  std::vector<int> out;
  int line_number = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    int value = -1;
    const auto [ptr, ec] = std::from_chars(line.data(), line.data() + line.size(), value);
    if (line.empty() || ec != std::errc() || ptr != line.data() + line.size() || value < 0) {
      throw DataError(fmt::format(
          "{}: line {} (frame {}): expected a pixel count (an integer >= 0), got \"{}\"",
          source_name, line_number, out.size(), line.substr(0, 80)));
    }
    out.push_back(value);
  }
  return out;
}

std::vector<int> ReadHandsOverlap(const std::filesystem::path& file) {
  return ParseHandsOverlap(ReadWholeFile(file), file.string());
}

void WriteHandsOverlap(const std::filesystem::path& file, const std::vector<int>& overlap_px) {
  std::string text;
  for (int px : overlap_px) text += fmt::format("{}\n", px);
  WriteFileAtomically(file, text);
}

}  // namespace handtrack::datasets
