#include "datasets/prediction_text.h"

#include <fmt/format.h>

#include <cmath>

#include "datasets/file_io.h"
#include "datasets/number_text.h"

namespace handtrack::datasets {
namespace {

constexpr std::string_view kWhitespace = " \t\r\f\v";

// A line as quoted in messages: cut after 80 characters.
std::string Quote(std::string_view line) {
  constexpr size_t kMax = 80;
  if (line.size() <= kMax) return std::string(line);
  return fmt::format("{}... ({} characters)", line.substr(0, kMax), line.size());
}

std::vector<std::string_view> Tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t start = line.find_first_not_of(kWhitespace);
  while (start != std::string_view::npos) {
    const size_t end = line.find_first_of(kWhitespace, start);
    tokens.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    start = end == std::string_view::npos ? end : line.find_first_not_of(kWhitespace, end);
  }
  return tokens;
}

}  // namespace

std::vector<JointsFrame> ParsePredictionText(std::string_view text, const std::string& source,
                                             int min_joints) {
  // Lines as std::getline splits them; blank lines are only allowed at the end.
  std::vector<std::string_view> lines;
  for (size_t start = 0; start < text.size();) {
    const size_t newline = text.find('\n', start);
    lines.push_back(
        text.substr(start, newline == std::string_view::npos ? newline : newline - start));
    start = newline == std::string_view::npos ? text.size() : newline + 1;
  }
  while (!lines.empty() && lines.back().find_first_not_of(kWhitespace) == std::string_view::npos)
    lines.pop_back();

  std::vector<JointsFrame> frames;
  size_t first_joints = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    const size_t line_number = i + 1, frame = i;
    const std::vector<std::string_view> tokens = Tokens(lines[i]);
    if (tokens.empty()) {
      throw DataError(fmt::format(
          "{}: line {} (frame {}): empty line (one line per frame; blank lines only at the end)",
          source, line_number, frame));
    }
    // The numbers first: "cannot parse" says more about a line than its count does.
    JointsFrame joints_mm(tokens.size() / 3 + 1);
    for (size_t t = 0; t < tokens.size(); ++t) {
      const std::optional<double> value = ParseDouble(tokens[t]);
      if (!value) {
        throw DataError(fmt::format("{}: line {} (frame {}): cannot parse \"{}\" as a number",
                                    source, line_number, frame, Quote(tokens[t])));
      }
      if (!std::isfinite(*value)) {
        throw DataError(fmt::format("{}: line {} (frame {}): value \"{}\" (joint {}) is not finite",
                                    source, line_number, frame, tokens[t], t / 3 + 1));
      }
      joints_mm[t / 3][t % 3] = *value;
    }
    if (tokens.size() % 3 != 0) {
      throw DataError(fmt::format(
          "{}: line {} (frame {}): {} numbers, not a multiple of 3 (x y z per joint) in \"{}\"",
          source, line_number, frame, tokens.size(), Quote(lines[i])));
    }
    const size_t joints = tokens.size() / 3;
    if (joints < static_cast<size_t>(min_joints)) {
      throw DataError(
          fmt::format("{}: line {} (frame {}): {} joints, but joint {} is asked for (a fingertip)",
                      source, line_number, frame, joints, min_joints));
    }
    if (i == 0) first_joints = joints;
    if (joints != first_joints) {
      throw DataError(fmt::format("{}: line {} (frame {}): {} joints, but line 1 has {}", source,
                                  line_number, frame, joints, first_joints));
    }
    joints_mm.resize(joints);
    frames.push_back(std::move(joints_mm));
  }
  return frames;
}

std::vector<JointsFrame> ReadPredictionText(const std::filesystem::path& file, int min_joints) {
  return ParsePredictionText(ReadWholeFile(file), file.string(), min_joints);
}

void WritePredictionText(const std::filesystem::path& file,
                         const std::vector<JointsFrame>& frames) {
  std::string out;
  for (size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].size() != frames.front().size() || frames[f].empty()) {
      throw DataError(fmt::format("{}: frame {} has {} joints, frame 0 has {}", file.string(), f,
                                  frames[f].size(), frames.front().size()));
    }
    std::string line;
    for (const Eigen::Vector3d& p : frames[f]) {
      if (!p.allFinite()) {
        throw DataError(fmt::format("{}: frame {}: joint ({}, {}, {}) is not finite", file.string(),
                                    f, p.x(), p.y(), p.z()));
      }
      // fmt's "{}" for a double is its shortest round-trip form.
      line += fmt::format("{}{} {} {}", line.empty() ? "" : " ", p.x(), p.y(), p.z());
    }
    out += line + '\n';
  }
  WriteFileAtomically(file, out);
}

}  // namespace handtrack::datasets
