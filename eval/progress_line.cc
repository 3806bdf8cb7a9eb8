#include "eval/progress_line.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace handtrack::eval {

ProgressLine::ProgressLine(bool enabled, bool in_place)
    : enabled_(enabled), in_place_(in_place && isatty(fileno(stderr))) {}

void ProgressLine::Frame(const std::string& method, const std::string& sequence,
                         std::chrono::steady_clock::time_point start, int i, int n) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const bool done = i + 1 == n;
  std::lock_guard lock(mutex_);
  if (!done && (!in_place_ || now - last_ < std::chrono::milliseconds(200))) return;
  last_ = now;
  const double s = std::chrono::duration<double>(now - start).count();
  fmt::print(stderr, "{}[{}] {:<12} frame {:4d}/{:<4d} {:7.1f} fps{}", in_place_ ? "\r" : "",
             method, sequence, i + 1, n, s > 0 ? (i + 1) / s : 0.0, done ? "\n" : "");
  std::fflush(stderr);
}

void ProgressLine::Print(const std::string& text) {
  std::lock_guard lock(mutex_);
  fmt::print(stderr, "{}", text);
}

}  // namespace handtrack::eval
