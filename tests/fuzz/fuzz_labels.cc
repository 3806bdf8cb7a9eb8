// libFuzzer target: the label parsers (Pos3D and Pos2D text, label_text.h) on arbitrary
// bytes. They must either return frames whose valid points are finite and not the
// missing-marker value, with invalid points at zero, or throw DataError; anything else (a
// crash, a sanitizer report, another exception) is a bug.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "datasets/data_error.h"
#include "datasets/label_text.h"

namespace {

using handtrack::datasets::kNumLabelPoints;

template <typename Point>
void CheckPoint(const Point& p, bool valid) {
  for (int i = 0; i < p.size(); ++i) {
    const bool ok = valid ? std::isfinite(p[i]) && std::abs(p[i]) < 3.2e7 : p[i] == 0.0;
    if (!ok) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& frame : handtrack::datasets::ParsePos3D(text, "fuzz")) {
      for (int i = 0; i < kNumLabelPoints; ++i) CheckPoint(frame.point_mm[i], frame.valid[i]);
    }
  } catch (const handtrack::datasets::DataError&) {
  }
  try {
    for (const auto& frame : handtrack::datasets::ParsePos2D(text, "fuzz")) {
      for (int i = 0; i < kNumLabelPoints; ++i) CheckPoint(frame.uv[i], frame.valid[i]);
    }
  } catch (const handtrack::datasets::DataError&) {
  }
  return 0;
}
