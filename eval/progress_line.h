// A progress line on stderr for runs over many frames (eval, track): rewritten in place on
// a terminal when one sequence runs at a time; otherwise one line per finished sequence,
// so that logs stay short and parallel sequences do not overwrite each other.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace handtrack::eval {

class ProgressLine {
 public:
  ProgressLine(bool enabled, bool in_place);

  // Frame i (0-based) of n of `sequence` done by `method`, the sequence started at start.
  void Frame(const std::string& method, const std::string& sequence,
             std::chrono::steady_clock::time_point start, int i, int n);
  // A line of its own (e.g. a warning), not interleaved with another thread's.
  void Print(const std::string& text);

 private:
  bool enabled_, in_place_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace handtrack::eval
