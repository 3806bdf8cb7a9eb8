#include "datasets/depth_format.h"

namespace handtrack::datasets {

const char* DepthEncodingName(DepthEncoding encoding) {
  switch (encoding) {
    case DepthEncoding::kU16:
      return "u16";
    case DepthEncoding::kNyuRgb:
      return "nyu_rgb";
  }
  return "unknown";
}

std::optional<DepthEncoding> ParseDepthEncoding(const std::string& name) {
  for (DepthEncoding e : {DepthEncoding::kU16, DepthEncoding::kNyuRgb}) {
    if (name == DepthEncodingName(e)) return e;
  }
  return std::nullopt;
}

std::string DepthEncodingNames() {
  return std::string(DepthEncodingName(DepthEncoding::kU16)) + ", " +
         DepthEncodingName(DepthEncoding::kNyuRgb);
}

}  // namespace handtrack::datasets
