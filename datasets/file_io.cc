#include "datasets/file_io.h"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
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

void CreateFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw DataError(fmt::format("{}: cannot create the folder: {}", dir.string(), ec.message()));
}

void WriteFileAtomically(const fs::path& file, std::string_view bytes) {
  AtomicFile atomic(file);
  std::ofstream out(atomic.temp_path(), std::ios::binary | std::ios::trunc);
  if (!out) throw DataError(fmt::format("{}: cannot open for writing", file.string()));
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();  // flushes: a full disk shows here
  if (!out) throw DataError(fmt::format("{}: write failed", file.string()));
  atomic.Commit();
}

AtomicFile::AtomicFile(fs::path file) : file_(std::move(file)) {
  temp_ = file_;
  temp_ += fmt::format(".tmp.{}", getpid());
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  std::error_code ec;
  fs::remove(temp_, ec);
}

void AtomicFile::Commit() {
  std::error_code ec;
  fs::rename(temp_, file_, ec);
  if (ec) {
    throw DataError(fmt::format("{}: cannot replace it with {}: {}", file_.string(),
                                temp_.filename().string(), ec.message()));
  }
  committed_ = true;
}

int RemoveStaleTemporaryFiles(const fs::path& dir) {
  std::error_code ec;
  int removed = 0;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const size_t at = name.rfind(".tmp.");
    if (at == std::string::npos || at + 5 == name.size()) continue;
    const std::string pid_text = name.substr(at + 5);
    if (pid_text.size() > 9 || pid_text.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const long pid = std::strtol(pid_text.c_str(), nullptr, 10);
    if (pid <= 0) continue;
    // A writer still running (this process, or another in the same folder) keeps its file.
    if (pid == getpid() || kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    removed += fs::remove(entry.path(), ec);
  }
  return removed;
}

}  // namespace handtrack::datasets
