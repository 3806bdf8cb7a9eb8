#include "eval/provenance.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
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

std::string DatasetHash(const std::filesystem::path& dir, bool top_level_files) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    // The data a run reads: sequence folders and camera.json, not side files such as a
    // contact sheet or a generator's stamp.
    const std::filesystem::path rel = e.path().lexically_relative(dir);
    if (top_level_files || std::distance(rel.begin(), rel.end()) >= 2 || rel == "camera.json")
      files.push_back(rel);
  }
  return FilesHash(dir, std::move(files));
}

std::string FilesHash(const std::filesystem::path& dir, std::vector<std::filesystem::path> files) {
  std::sort(files.begin(), files.end());
  // FNV-1a 64 over 8-byte words (little-endian; a last partial word byte by byte): a
  // byte at a time, its multiply chain made the hash of synthdexter's 250 MB the largest
  // serial part of an eval.
  uint64_t h = 0xcbf29ce484222325ull;
  constexpr uint64_t kPrime = 0x100000001b3ull;
  auto mix = [&h](const char* data, size_t n) {
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      uint64_t word;
      std::memcpy(&word, data + i, 8);
      h = (h ^ word) * kPrime;
    }
    for (; i < n; ++i) h = (h ^ static_cast<unsigned char>(data[i])) * kPrime;
  };
  std::vector<char> buf(1 << 16);
  for (const auto& rel : files) {
    const std::string name = rel.generic_string();
    mix(name.data(), name.size() + 1);
    std::ifstream in(dir / rel, std::ios::binary);
    while (in.read(buf.data(), buf.size()) || in.gcount() > 0) mix(buf.data(), in.gcount());
  }
  return fmt::format("fnv1a64w:{:016x}", h);
}

std::string ProgramHash() {
  const std::filesystem::path dir = "/proc/self", exe = "exe";
  if (!std::ifstream(dir / exe, std::ios::binary)) return "unknown";
  return FilesHash(dir, {exe});
}

nlohmann::json DatasetInfo(const std::filesystem::path& dir) {
  std::ifstream in(dir / "synth_info.json");
  if (!in) return nlohmann::json::object();
  nlohmann::json info = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (info.is_discarded() || !info.is_object())
    return {{"error", (dir / "synth_info.json").string() + ": not a JSON object"}};
  return info;
}

}  // namespace handtrack::eval
