#include "datasets/dexter_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <system_error>
#include <variant>

#include "datasets/png_header.h"
#include "datasets/png_io.h"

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

// Parses the whole of `text` as a double; nullopt when anything is left over.
// from_chars is locale-independent and accepts "3.2001e+007"; it rejects a leading '+',
// which is skipped here (but not "+-1").
std::optional<double> ParseDouble(std::string_view text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin != end && *begin == '-') return std::nullopt;
  }
  double value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || begin == end) return std::nullopt;
  return value;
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
    fields.push_back(Trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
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

}  // namespace

std::string ReadWholeFile(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw DataError(fmt::format("{}: file does not exist", file.string()));
  if (!fs::is_regular_file(file, ec)) {
    throw DataError(fmt::format("{}: not a regular file", file.string()));
  }
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw DataError(fmt::format("{}: cannot open for reading", file.string()));
  std::string content(static_cast<size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(content.data(), static_cast<std::streamsize>(content.size()));
  if (!in) throw DataError(fmt::format("{}: read error", file.string()));
  return content;
}

namespace {

// Opens `file` for writing and throws when that is impossible.
std::ofstream OpenForWriting(const fs::path& file) {
  std::ofstream out(file, std::ios::trunc);
  if (!out) throw DataError(fmt::format("{}: cannot open for writing", file.string()));
  return out;
}

void FinishWriting(std::ofstream& out, const fs::path& file) {
  out.close();
  if (!out) throw DataError(fmt::format("{}: write failed", file.string()));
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

// The depth PNGs of a sequence sorted by frame number. Gaps in the numbering are only
// reported: the frames are then taken in sorted order, which is what the labels follow.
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

// True when some valid depth pixel around (u, v) is within tolerance of z.
bool DepthAgrees(const DepthImage& depth, int u, int v, double z, double tolerance_mm) {
  for (int dv = -1; dv <= 1; ++dv) {
    for (int du = -1; du <= 1; ++du) {
      const int x = u + du;
      const int y = v + dv;
      if (x < 0 || y < 0 || x >= depth.width || y >= depth.height) continue;
      const float d = depth.at(x, y);
      if (d > 0.f && std::abs(d - z) < tolerance_mm) return true;
    }
  }
  return false;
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
  std::ofstream out = OpenForWriting(file);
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
  FinishWriting(out, file);
}

void WritePos2D(const fs::path& file, const std::vector<Label2dFrame>& frames) {
  std::ofstream out = OpenForWriting(file);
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
  FinishWriting(out, file);
}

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

  static const char* const kKeys[] = {"fx",     "fy",           "cx",
                                      "cy",     "width",        "height",
                                      "note",   "depth_unit_mm", "depth_encoding"};
  for (const auto& item : json.items()) {
    const std::string& key = item.key();  // (clang 14 cannot capture a structured binding)
    if (std::find_if(std::begin(kKeys), std::end(kKeys),
                     [&](const char* k) { return key == k; }) == std::end(kKeys)) {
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
      throw DataError(fmt::format(
          "{}: key \"depth_unit_mm\" must be a positive number of millimetres, got {}",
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
  std::ofstream out = OpenForWriting(file);
  out << json.dump(2) << '\n';
  FinishWriting(out, file);
}

DepthImage DecodeDepthPng(std::span<const uint8_t> bytes, const CameraIntrinsics& camera,
                          const std::string& source_name, const DepthFormat& format) {
  const auto header = ReadPngHeader(bytes);
  if (const std::string* problem = std::get_if<std::string>(&header)) {
    throw DataError(fmt::format("{}: cannot decode image: {}", source_name, *problem));
  }
  const PngHeader& png = std::get<PngHeader>(header);
  if (png.width != static_cast<uint32_t>(camera.width) ||
      png.height != static_cast<uint32_t>(camera.height)) {
    throw DataError(fmt::format("{}: image is {}x{} but the camera is {}x{}", source_name,
                                png.width, png.height, camera.width, camera.height));
  }
  const PngImage image = DecodePng(bytes, source_name);
  const bool nyu = format.encoding == DepthEncoding::kNyuRgb;
  if (!nyu && (image.bit_depth != 16 || image.channels != 1)) {
    throw DataError(fmt::format("{}: expected 16-bit single-channel depth, got {}", source_name,
                                image.Describe()));
  }
  if (nyu && (image.bit_depth != 8 || image.channels != 3)) {
    throw DataError(fmt::format("{}: depth encoding nyu_rgb expects an 8-bit 3-channel image, got {}",
                                source_name, image.Describe()));
  }
  DepthImage depth(image.width, image.height);
  const size_t n = static_cast<size_t>(image.width) * image.height;
  if (nyu) {
    for (size_t i = 0; i < n; ++i) {  // R, G, B: G the high byte, B the low one
      const unsigned raw = (static_cast<unsigned>(image.samples[3 * i + 1]) << 8) |
                           image.samples[3 * i + 2];
      depth.depth_mm[i] = RawToDepthMm(raw, format.unit_mm);
    }
  } else {
    for (size_t i = 0; i < n; ++i) depth.depth_mm[i] = RawToDepthMm(image.samples[i], format.unit_mm);
  }
  return depth;
}

DepthImage ReadDepthPng(const fs::path& file, const CameraIntrinsics& camera,
                        const DepthFormat& format) {
  const std::string bytes = ReadWholeFile(file);
  return DecodeDepthPng(
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()),
      camera, file.string(), format);
}

void WriteDepthPng(const fs::path& file, int width, int height, const std::vector<uint16_t>& raw) {
  if (width <= 0 || height <= 0) {
    throw DataError(
        fmt::format("{}: image size {}x{} is not positive", file.string(), width, height));
  }
  if (raw.size() != static_cast<size_t>(width) * height) {
    throw DataError(fmt::format("{}: {} depth values for a {}x{} image ({} expected)",
                                file.string(), raw.size(), width, height,
                                static_cast<size_t>(width) * height));
  }
  WritePng(file, width, height, 1, 16, raw);
}

const char* LabelAxesName(LabelAxes axes) {
  switch (axes) {
    case LabelAxes::kAsIs:
      return "as-is";
    case LabelAxes::kNegateX:
      return "neg-x";
    case LabelAxes::kNegateY:
      return "neg-y";
    case LabelAxes::kNegateXY:
      return "neg-xy";
  }
  return "unknown";
}

std::optional<LabelAxes> ParseLabelAxes(const std::string& name) {
  for (LabelAxes axes :
       {LabelAxes::kAsIs, LabelAxes::kNegateX, LabelAxes::kNegateY, LabelAxes::kNegateXY}) {
    if (name == LabelAxesName(axes)) return axes;
  }
  return std::nullopt;
}

LabelFrame ApplyLabelAxes(LabelAxes axes, const LabelFrame& frame) {
  const bool negate_x = axes == LabelAxes::kNegateX || axes == LabelAxes::kNegateXY;
  const bool negate_y = axes == LabelAxes::kNegateY || axes == LabelAxes::kNegateXY;
  LabelFrame result = frame;
  for (int i = 0; i < kNumLabelPoints; ++i) {
    if (!result.valid[i]) continue;  // invalid points stay at zero
    if (negate_x) result.point_mm[i].x() = -result.point_mm[i].x();
    if (negate_y) result.point_mm[i].y() = -result.point_mm[i].y();
  }
  return result;
}

AxisCheck CheckLabelAxes(const std::vector<DepthImage>& depth,
                         const std::vector<LabelFrame>& labels, const CameraIntrinsics& camera,
                         int max_frames, double tolerance_mm) {
  size_t frames = std::min(depth.size(), labels.size());
  if (max_frames >= 0) frames = std::min(frames, static_cast<size_t>(max_frames));

  AxisCheck check;
  std::array<int, 4> agreeing{};
  for (size_t f = 0; f < frames; ++f) {
    const DepthImage& image = depth[f];
    if (image.depth_mm.size() != static_cast<size_t>(image.width) * image.height) {
      throw DataError(fmt::format("axis check: frame {}: depth image is {}x{} but holds {} values",
                                  f, image.width, image.height, image.depth_mm.size()));
    }
    for (int i = 0; i < kNumLabelPoints; ++i) {
      if (!labels[f].valid[i] || !labels[f].point_mm[i].allFinite()) continue;
      ++check.points_tested;
      for (int c = 0; c < 4; ++c) {
        const Eigen::Vector3d p = ApplyLabelAxes(static_cast<LabelAxes>(c), labels[f]).point_mm[i];
        const std::optional<Eigen::Vector2d> pixel = camera.Project(p);
        if (!pixel || !pixel->allFinite()) continue;
        const double u = std::round(pixel->x());
        const double v = std::round(pixel->y());
        if (u < 0 || v < 0 || u >= image.width || v >= image.height) continue;
        if (DepthAgrees(image, static_cast<int>(u), static_cast<int>(v), p.z(), tolerance_mm)) {
          ++agreeing[c];
        }
      }
    }
  }
  if (check.points_tested == 0) return check;  // nothing to judge: agrees stays false

  for (int c = 0; c < 4; ++c) {
    check.agree_fraction[c] = static_cast<double>(agreeing[c]) / check.points_tested;
    // Strictly greater: ties go to the lower enum value.
    if (check.agree_fraction[c] > check.agree_fraction[static_cast<int>(check.chosen)]) {
      check.chosen = static_cast<LabelAxes>(c);
    }
  }
  check.agrees = check.agree_fraction[static_cast<int>(check.chosen)] >= 0.5;
  return check;
}

std::vector<std::string> ListSequences(const fs::path& root) {
  std::error_code ec;
  if (!fs::exists(root, ec)) {
    throw DataError(fmt::format("dataset root {} does not exist", root.string()));
  }
  if (!fs::is_directory(root, ec)) {
    throw DataError(fmt::format("dataset root {} is not a directory", root.string()));
  }
  fs::directory_iterator it(root, ec);
  if (ec)
    throw DataError(fmt::format("cannot list dataset root {}: {}", root.string(), ec.message()));
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : it) {
    if (entry.is_directory(ec) && fs::is_directory(entry.path() / "tof" / "depth", ec)) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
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

Sequence ReadSequence(const fs::path& root, const std::string& name,
                      const SequenceOptions& options) {
  Sequence seq;
  seq.name = name;
  seq.dir = root / name;
  const CameraFile camera_file = ReadDatasetCameraFile(root);  // also checks that root exists
  seq.camera = camera_file.camera;
  seq.depth_format = camera_file.depth;
  std::error_code ec;
  if (!fs::is_directory(seq.dir, ec)) {
    throw DataError(fmt::format("sequence {}: folder {} does not exist", name, seq.dir.string()));
  }

  // The depth first: an empty sequence folder is reported as such, not as missing labels.
  seq.depth_files = ListDepthFiles(seq.dir / "tof" / "depth", name, seq.warnings);
  const fs::path label_file = seq.dir / "annotations" / "Pos3D.txt";
  std::vector<LabelFrame> raw_labels = ReadPos3D(label_file);
  if (raw_labels.empty()) {
    throw DataError(fmt::format("sequence {}: {} contains no frames", name, label_file.string()));
  }

  if (options.max_frames >= 0) {
    const size_t limit = static_cast<size_t>(options.max_frames);
    if (raw_labels.size() > limit) raw_labels.resize(limit);
    if (seq.depth_files.size() > limit) seq.depth_files.resize(limit);
  }
  if (seq.depth_files.size() != raw_labels.size()) {
    const size_t common = std::min(seq.depth_files.size(), raw_labels.size());
    seq.warnings.push_back(
        fmt::format("sequence {}: {} depth frames but {} label frames; using the first {}", name,
                    seq.depth_files.size(), raw_labels.size(), common));
    seq.depth_files.resize(common);
    raw_labels.resize(common);
  }

  const size_t first = std::min<size_t>(kAxisCheckFrames, seq.depth_files.size());
  for (size_t f = 0; f < first; ++f) seq.first_depth.push_back(ReadSequenceFrame(seq, f));

  seq.axis_check = CheckLabelAxes(seq.first_depth, raw_labels, seq.camera);
  if (options.label_axes) {
    // The caller knows better; the fractions stay for reporting.
    seq.axis_check.overridden = true;
    seq.axis_check.chosen = *options.label_axes;
    seq.axis_check.agrees =
        seq.axis_check.points_tested > 0 &&
        seq.axis_check.agree_fraction[static_cast<int>(*options.label_axes)] >= 0.5;
  } else if (!seq.axis_check.agrees) {
    const auto& fr = seq.axis_check.agree_fraction;
    if (seq.axis_check.points_tested == 0) {
      seq.warnings.push_back(fmt::format(
          "sequence {}: no valid label points to check the label axes; using as-is", name));
    } else {
      seq.warnings.push_back(fmt::format(
          "sequence {}: no label axis convention agrees with the depth ({} points tested; "
          "as-is {:.2f}, neg-x {:.2f}, neg-y {:.2f}, neg-xy {:.2f}); using {}",
          name, seq.axis_check.points_tested, fr[0], fr[1], fr[2], fr[3],
          LabelAxesName(seq.axis_check.chosen)));
    }
  }

  seq.labels.reserve(raw_labels.size());
  for (const LabelFrame& frame : raw_labels) {
    seq.labels.push_back(ApplyLabelAxes(seq.axis_check.chosen, frame));
  }
  return seq;
}

DepthImage ReadSequenceFrame(const Sequence& seq, size_t f) {
  if (f < seq.first_depth.size()) return seq.first_depth[f];
  if (f >= seq.depth_files.size()) {
    throw std::out_of_range(fmt::format("sequence {}: frame {} of {}", seq.name, f,
                                        seq.depth_files.size()));
  }
  try {
    return ReadDepthPng(seq.depth_files[f], seq.camera, seq.depth_format);
  } catch (const DataError& e) {
    throw DataError(fmt::format("sequence {} frame {}: {}", seq.name, f, e.what()));
  }
}

}  // namespace handtrack::datasets
