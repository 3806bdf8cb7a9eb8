#include "eval/provenance.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <vector>

namespace handtrack::eval {

namespace {

std::string CommandOutput(const std::string& cmd) {
  std::string out;
  if (FILE* pipe = popen(cmd.c_str(), "r")) {
    std::array<char, 128> buf{};
    while (fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    pclose(pipe);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

std::string GitRevision(const std::filesystem::path& source_dir) {
  const std::string dir = source_dir.string();
  const std::string rev =
      CommandOutput(fmt::format("git -C '{}' describe --always --abbrev=12 2>/dev/null", dir));
  if (rev.empty()) return "unknown";
  // "-dirty" when a tracked file outside results/ differs from the commit: the results a
  // run writes into results/ do not make the code that wrote them dirty.
  const std::string changed = CommandOutput(fmt::format(
      "git -C '{}' status --porcelain --untracked-files=no -- . ':(exclude)results' 2>/dev/null",
      dir));
  return changed.empty() ? rev : rev + "-dirty";
}

std::string DatasetHash(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    // The data a run reads: sequence folders and camera.json, not side files such as a
    // contact sheet or a generator's stamp.
    const std::filesystem::path rel = std::filesystem::relative(e.path(), dir);
    if (std::distance(rel.begin(), rel.end()) >= 2 || rel == "camera.json")
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  uint64_t h = 0xcbf29ce484222325ull;
  auto mix = [&h](const char* data, size_t n) {
    for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<unsigned char>(data[i])) * 0x100000001b3ull;
  };
  std::vector<char> buf(1 << 16);
  for (const auto& f : files) {
    const std::string rel = std::filesystem::relative(f, dir).generic_string();
    mix(rel.data(), rel.size() + 1);
    std::ifstream in(f, std::ios::binary);
    while (in.read(buf.data(), buf.size()) || in.gcount() > 0) mix(buf.data(), in.gcount());
  }
  return fmt::format("fnv1a64:{:016x}", h);
}

}  // namespace handtrack::eval
