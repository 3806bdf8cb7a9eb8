#include "datasets/label_text.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <sstream>

#include "datasets/file_io.h"
#include "datasets/number_text.h"

// Frame indices in messages are 0-based (the index into the returned vectors); line
// numbers are 1-based (what an editor shows).

namespace handtrack::datasets {
namespace fs = std::filesystem;

namespace {

// Coordinates at or beyond this magnitude are Dexter's "not annotated" marker (3.2001e7).
constexpr double kMarkerThreshold = 3.2e7;

std::string_view Trim(std::string_view s) {
  const char* ws = " \t\r\n\f\v";
  const size_t begin = s.find_first_not_of(ws);
  if (begin == std::string_view::npos) return {};
  const size_t end = s.find_last_not_of(ws);
  return s.substr(begin, end - begin + 1);
}

// A line as quoted in messages: cut after 80 characters, so that a binary file read as
// labels does not flood the terminal.
std::string Quote(std::string_view line) {
  constexpr size_t kMax = 80;
  if (line.size() <= kMax) return std::string(line);
  return fmt::format("{}... ({} characters)", line.substr(0, kMax), line.size());
}

// One parsed label line: N comma-separated finite numbers.
template <int N>
struct LabelLine {
  std::array<double, N> values{};
  bool valid = true;  // false when any coordinate is the missing marker
};

template <int N>
LabelLine<N> ParseLabelLine(const std::string& source, int line_number, int frame,
                            std::string_view line) {
  const char* format = N == 3 ? "x, y, z" : "u, v";
  std::vector<std::string_view> fields;
  for (size_t start = 0;;) {
    const size_t comma = line.find(',', start);
    fields.push_back(
        Trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }

  if (static_cast<int>(fields.size()) != N) {
    throw DataError(
        fmt::format("{}: line {} (frame {}): expected {} comma-separated values \"{}\", got \"{}\"",
                    source, line_number, frame, N, format, Quote(line)));
  }
  LabelLine<N> result;
  for (int i = 0; i < N; ++i) {
    const std::optional<double> value = ParseDouble(fields[i]);
    if (!value) {
      throw DataError(
          fmt::format("{}: line {} (frame {}): cannot parse \"{}\" as a number in \"{}\"", source,
                      line_number, frame, Quote(fields[i]), Quote(line)));
    }
    if (!std::isfinite(*value)) {
      throw DataError(fmt::format("{}: line {} (frame {}): value \"{}\" is not finite in \"{}\"",
                                  source, line_number, frame, fields[i], Quote(line)));
    }
    result.values[i] = *value;
    if (std::abs(*value) >= kMarkerThreshold) result.valid = false;
  }
  if (!result.valid) result.values.fill(0.0);
  return result;
}

// Parses label text as frames of kNumLabelPoints lines of N values. Blank lines separate
// frames; any number of them is accepted between frames, but not inside a frame.
template <int N>
std::vector<std::array<LabelLine<N>, kNumLabelPoints>> ParseLabelText(std::string_view text,
                                                                      const std::string& source) {
  std::vector<std::array<LabelLine<N>, kNumLabelPoints>> frames;
  std::array<LabelLine<N>, kNumLabelPoints> current;
  int points_in_frame = 0;
  int line_number = 0;
  // Lines as std::getline splits them: a final newline does not start another line.
  for (size_t start = 0; start < text.size();) {
    const size_t newline = text.find('\n', start);
    const std::string_view raw =
        text.substr(start, newline == std::string_view::npos ? newline : newline - start);
    start = newline == std::string_view::npos ? text.size() : newline + 1;
    ++line_number;
    const std::string_view line = Trim(raw);
    const int frame = static_cast<int>(frames.size());
    if (line.empty()) {
      if (points_in_frame != 0) {
        throw DataError(
            fmt::format("{}: line {}: frame {} has only {} of {} points before the blank line",
                        source, line_number, frame, points_in_frame, kNumLabelPoints));
      }
      continue;
    }
    current[points_in_frame++] = ParseLabelLine<N>(source, line_number, frame, line);
    // A frame ends after its sixth point even when the blank line after it is missing.
    if (points_in_frame == kNumLabelPoints) {
      frames.push_back(current);
      points_in_frame = 0;
    }
  }
  if (points_in_frame != 0) {
    throw DataError(
        fmt::format("{}: last frame {} is partial: {} of {} points at end of file (line {})",
                    source, frames.size(), points_in_frame, kNumLabelPoints, line_number));
  }
  return frames;
}

// A valid point must survive the round trip: finite and not mistakable for the marker.
template <typename Vector>
void CheckWritablePoint(const fs::path& file, size_t frame, int point, const Vector& p) {
  for (int i = 0; i < p.size(); ++i) {
    if (!std::isfinite(p[i]) || std::abs(p[i]) >= kMarkerThreshold) {
      throw DataError(
          fmt::format("{}: frame {} point {}: coordinate {} cannot be written as a valid value",
                      file.string(), frame, point, p[i]));
    }
  }
}

}  // namespace

std::vector<LabelFrame> ParsePos3D(std::string_view text, const std::string& source_name) {
  std::vector<LabelFrame> frames;
  for (const auto& lines : ParseLabelText<3>(text, source_name)) {
    LabelFrame frame;
    for (int i = 0; i < kNumLabelPoints; ++i) {
      frame.point_mm[i] = {lines[i].values[0], lines[i].values[1], lines[i].values[2]};
      frame.valid[i] = lines[i].valid;
    }
    frames.push_back(frame);
  }
  return frames;
}

std::vector<Label2dFrame> ParsePos2D(std::string_view text, const std::string& source_name) {
  std::vector<Label2dFrame> frames;
  for (const auto& lines : ParseLabelText<2>(text, source_name)) {
    Label2dFrame frame;
    for (int i = 0; i < kNumLabelPoints; ++i) {
      frame.uv[i] = {lines[i].values[0], lines[i].values[1]};
      frame.valid[i] = lines[i].valid;
    }
    frames.push_back(frame);
  }
  return frames;
}

std::vector<LabelFrame> ReadPos3D(const fs::path& file) {
  return ParsePos3D(ReadWholeFile(file), file.string());
}

std::vector<Label2dFrame> ReadPos2D(const fs::path& file) {
  return ParsePos2D(ReadWholeFile(file), file.string());
}

void WritePos3D(const fs::path& file, const std::vector<LabelFrame>& frames) {
  std::ostringstream out;
  for (size_t f = 0; f < frames.size(); ++f) {
    for (int i = 0; i < kNumLabelPoints; ++i) {
      const Eigen::Vector3d& p = frames[f].point_mm[i];
      if (!frames[f].valid[i]) {
        out << "3.2001e+007, 3.2001e+007, 3.2001e+007\n";  // the real files' spelling
        continue;
      }
      CheckWritablePoint(file, f, i, p);
      out << fmt::format("{:.4f}, {:.4f}, {:.4f}\n", p.x(), p.y(), p.z());
    }
    out << '\n';
  }
  WriteFileAtomically(file, out.str());
}

void WritePos2D(const fs::path& file, const std::vector<Label2dFrame>& frames) {
  std::ostringstream out;
  for (size_t f = 0; f < frames.size(); ++f) {
    for (int i = 0; i < kNumLabelPoints; ++i) {
      const Eigen::Vector2d& p = frames[f].uv[i];
      if (!frames[f].valid[i]) {
        out << "3.2001e+007, 3.2001e+007\n";
        continue;
      }
      CheckWritablePoint(file, f, i, p);
      out << fmt::format("{:.4f}, {:.4f}\n", p.x(), p.y());
    }
    out << '\n';
  }
  WriteFileAtomically(file, out.str());
}

}  // namespace handtrack::datasets
