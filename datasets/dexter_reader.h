// Reader for the Dexter 1 layout (Sridhar, Oulasvirta, Theobalt, ICCV 2013), which the
// synthetic benchmark also writes:
//
//   <root>/camera.json                      optional, see ReadCameraFile
//   <root>/<seq>/tof/depth/*.png            16-bit z-depth in mm, sorted by the number in the name
//   <root>/<seq>/annotations/Pos3D.txt      per frame 6 lines "x, y, z" (mm), then a blank line
//   <root>/<seq>/annotations/Pos2D.txt      optional, per frame 6 lines "u, v"
//
// Label point order: thumb, index, middle, ring, little fingertip, palm centre.
// A coordinate of 3.2001e7 marks a marker that was not annotated: kept as invalid.
// Depth of 0 or >= 32001 (mm) is no measurement and becomes 0 in the DepthImage
// (depth_format.h: other encodings and units).
//
// Every function here throws DataError on bad input, with a message naming the file,
// the frame (or line) and the problem.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/depth_format.h"
#include "tracker/depth_image.h"

namespace handtrack::datasets {

struct DataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The bytes of a file; DataError naming it when it is missing, not a regular file or
// cannot be read.
std::string ReadWholeFile(const std::filesystem::path& file);

inline constexpr int kNumLabelPoints = 6;  // 5 fingertips (thumb..little), palm centre
inline constexpr int kPalmPoint = 5;
inline constexpr double kMissingMarker = 3.2001e7;
inline constexpr uint16_t kNoDepth = 32001;  // first raw value that means "no measurement"

template <int D>
std::array<Eigen::Matrix<double, D, 1>, kNumLabelPoints> ZeroPoints() {
  std::array<Eigen::Matrix<double, D, 1>, kNumLabelPoints> p;
  for (auto& x : p) x.setZero();
  return p;
}

struct LabelFrame {
  std::array<Eigen::Vector3d, kNumLabelPoints> point_mm = ZeroPoints<3>();
  std::array<bool, kNumLabelPoints> valid{};
};

struct Label2dFrame {
  std::array<Eigen::Vector2d, kNumLabelPoints> uv = ZeroPoints<2>();
  std::array<bool, kNumLabelPoints> valid{};
};

std::vector<LabelFrame> ReadPos3D(const std::filesystem::path& file);
std::vector<Label2dFrame> ReadPos2D(const std::filesystem::path& file);
// The same on text in memory (what ReadPos3D/ReadPos2D call after reading the file);
// `source_name` names the text in messages.
std::vector<LabelFrame> ParsePos3D(std::string_view text, const std::string& source_name);
std::vector<Label2dFrame> ParsePos2D(std::string_view text, const std::string& source_name);
// Invalid points are written as kMissingMarker, like the real files.
void WritePos3D(const std::filesystem::path& file, const std::vector<LabelFrame>& frames);
void WritePos2D(const std::filesystem::path& file, const std::vector<Label2dFrame>& frames);

// A camera.json: the intrinsics and how its depth PNGs are stored.
struct CameraFile {
  CameraIntrinsics camera;
  DepthFormat depth;
};

// camera.json keys: "fx", "fy", "cx", "cy" (numbers), "width", "height" (integers), all
// required; optional "depth_unit_mm" (number > 0, default 1), "depth_encoding" ("u16",
// default, or "nyu_rgb"; depth_format.h) and "note" (a string, ignored: where the values
// come from). Any other key is an error, so that a misspelt depth unit cannot pass
// silently.
CameraFile ReadCameraFile(const std::filesystem::path& file);
CameraIntrinsics ReadCameraJson(const std::filesystem::path& file);  // ReadCameraFile().camera
// Writes the six intrinsics keys (the depth keys keep their defaults).
void WriteCameraJson(const std::filesystem::path& file, const CameraIntrinsics& camera);

// Reads one depth PNG in `format` (default: 16-bit mm) and checks it has the camera's size.
DepthImage ReadDepthPng(const std::filesystem::path& file, const CameraIntrinsics& camera,
                        const DepthFormat& format = {});
// The same on the bytes of a PNG file in memory (what ReadDepthPng calls). The size in the
// PNG header is checked before decoding; `source_name` names the bytes in messages.
DepthImage DecodeDepthPng(std::span<const uint8_t> bytes, const CameraIntrinsics& camera,
                          const std::string& source_name, const DepthFormat& format = {});
// Writes raw 16-bit values (kNoDepth for "no measurement"), row-major.
void WriteDepthPng(const std::filesystem::path& file, int width, int height,
                   const std::vector<uint16_t>& raw);

// Axis convention of label files relative to the canonical camera frame (OpenCV's).
enum class LabelAxes { kAsIs = 0, kNegateX = 1, kNegateY = 2, kNegateXY = 3 };
const char* LabelAxesName(LabelAxes axes);
std::optional<LabelAxes> ParseLabelAxes(const std::string& name);  // "as-is", "neg-x", ...
LabelFrame ApplyLabelAxes(LabelAxes axes, const LabelFrame& frame);

struct AxisCheck {
  LabelAxes chosen = LabelAxes::kAsIs;
  std::array<double, 4> agree_fraction{};  // per convention, indexed by LabelAxes
  int points_tested = 0;
  bool agrees = false;  // the chosen convention puts at least half the points on depth
  bool overridden = false;
};

inline constexpr int kAxisCheckFrames = 30;  // frames ReadSequence's axis check looks at

// Tries the four conventions on the first `max_frames` frames: a labelled point agrees
// when it projects inside the image onto a valid depth pixel (3x3 neighbourhood) whose
// depth is within `tolerance_mm` of its z.
AxisCheck CheckLabelAxes(const std::vector<DepthImage>& depth,
                         const std::vector<LabelFrame>& labels, const CameraIntrinsics& camera,
                         int max_frames = kAxisCheckFrames, double tolerance_mm = 25.0);

struct SequenceOptions {
  std::optional<LabelAxes> label_axes;  // skips the axis check's choice when set
  int max_frames = -1;                  // read only the first frames; -1 = all
};

struct Sequence {
  std::string name;
  std::filesystem::path dir;
  CameraIntrinsics camera;
  DepthFormat depth_format;  // from camera.json
  std::vector<std::filesystem::path> depth_files;  // same length as labels
  // The first frames (at most kAxisCheckFrames), decoded for the axis check and kept so
  // that ReadSequenceFrame need not decode them again. The others are decoded on demand:
  // a whole sequence in memory would be 300 KB a frame.
  std::vector<DepthImage> first_depth;
  std::vector<LabelFrame> labels;  // in the canonical axes
  AxisCheck axis_check;
  std::vector<std::string> warnings;  // e.g. depth/label count mismatch
};

// Sequence folders under root: sub-folders that contain tof/depth, sorted by name.
std::vector<std::string> ListSequences(const std::filesystem::path& root);

// Camera of a dataset root: camera.json when present, else the Senz3D intrinsics (and
// 16-bit mm depth).
CameraFile ReadDatasetCameraFile(const std::filesystem::path& root);
CameraIntrinsics ReadDatasetCamera(const std::filesystem::path& root);

// Reads <root>/<name>: checks every depth file's name and decodes the first frames
// (first_depth), throwing on the first of them that is bad; the other frames are read by
// ReadSequenceFrame. Warnings (not errors): the depth and label counts differ (the common
// prefix is kept, both counts named); a gap in the frames' numbering (frames are taken in
// order); no label convention agrees with the depth.
Sequence ReadSequence(const std::filesystem::path& root, const std::string& name,
                      const SequenceOptions& options = {});

// Frame f (< depth_files.size()) of a sequence that ReadSequence read. Throws DataError
// naming the sequence, the frame and the file when the PNG is bad.
DepthImage ReadSequenceFrame(const Sequence& seq, size_t f);

}  // namespace handtrack::datasets
