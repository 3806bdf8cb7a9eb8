#include "datasets/file_io.h"

#include <fmt/format.h>

#include <system_error>

namespace handtrack::datasets {
namespace fs = std::filesystem;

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

std::ofstream OpenForWriting(const fs::path& file) {
  std::ofstream out(file, std::ios::trunc);
  if (!out) throw DataError(fmt::format("{}: cannot open for writing", file.string()));
  return out;
}

void FinishWriting(std::ofstream& out, const fs::path& file) {
  out.close();
  if (!out) throw DataError(fmt::format("{}: write failed", file.string()));
}

}  // namespace handtrack::datasets
