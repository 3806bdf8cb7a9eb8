// One-off vendoring step for tests/data/real_sequences (its PROVENANCE.md): hand and
// object masks from the source's registered colour images by the colour rules of
// hand_mask_rule.h, and a picture of the rules' result. Nothing else reads the source at
// run time.
//
//   make_hand_masks SOURCE DEST
//
// SOURCE/<seq>/c2d/c2d_N.png (8-bit RGB registered to depth); for every
// DEST/<seq>/tof/depth/depth_N.png writes DEST/<seq>/tof/mask/mask_N.png and
// DEST/<seq>/tof/object/object_N.png (8-bit grey, 0 / 255), and DEST/mask_rule.png: per
// sequence four evenly spaced frames, the colour image above, the same with the hand
// mask's outline in green and the object mask's in magenta below.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "datasets/camera_file.h"
#include "datasets/depth_png.h"
#include "datasets/depth_sequence.h"
#include "datasets/file_io.h"
#include "datasets/hand_mask_rule.h"
#include "datasets/png_io.h"

namespace fs = std::filesystem;
using namespace handtrack::datasets;

namespace {

PngImage ReadColour(const fs::path& file) {
  const std::string bytes = ReadWholeFile(file);
  PngImage image = DecodePng(
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()),
      file.string());
  if (image.bit_depth != 8 || image.channels != 3)
    throw DataError(fmt::format("{}: expected 8-bit RGB, got {}", file.string(), image.Describe()));
  return image;
}

// The colour image, and below it the same with the outlines (a mask pixel with a
// 4-neighbour outside it) of the hand mask in green and of the object mask in magenta.
std::vector<uint16_t> OutlineTile(const PngImage& colour, const std::vector<uint8_t>& hand,
                                  const std::vector<uint8_t>& object) {
  const int w = colour.width, h = colour.height;
  std::vector<uint16_t> tile(size_t(3) * w * 2 * h);
  std::copy(colour.samples.begin(), colour.samples.end(), tile.begin());
  std::copy(colour.samples.begin(), colour.samples.end(), tile.begin() + colour.samples.size());
  auto outline = [&](const std::vector<uint8_t>& mask, uint16_t r, uint16_t g, uint16_t b) {
    auto in = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && mask[y * w + x]; };
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (!in(x, y) || (in(x - 1, y) && in(x + 1, y) && in(x, y - 1) && in(x, y + 1))) continue;
        uint16_t* p = &tile[3 * (size_t(h + y) * w + x)];
        p[0] = r, p[1] = g, p[2] = b;
      }
    }
  };
  outline(object, 255, 0, 255);
  outline(hand, 0, 255, 0);
  return tile;
}

// The mask as an 8-bit grey PNG (0 / 255); returns its size in bytes.
size_t WriteMask(const fs::path& file, int w, int h, const std::vector<uint8_t>& mask) {
  std::vector<uint16_t> grey(mask.begin(), mask.end());
  for (uint16_t& g : grey) g *= 255;
  fs::create_directories(file.parent_path());
  WritePng(file, w, h, 1, 8, grey);
  return fs::file_size(file);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_hand_masks SOURCE DEST\n");
    return 2;
  }
  try {
    const fs::path source = argv[1], dest = argv[2];
    constexpr int kTiles = 4;
    const Recording recording = FindRecording(dest);
    const CameraFile camera = ReadDatasetCameraFile(dest);
    const int w = camera.camera.width, h = camera.camera.height;
    // Rows of tiles (each 2h high), kTiles wide.
    std::vector<uint16_t> picture;
    size_t bytes = 0;
    for (const std::string& name : recording.sequences) {
      const Sequence seq = ReadDepthSequence(recording, name);
      std::vector<std::vector<uint16_t>> tiles;
      for (size_t f = 0; f < seq.depth_files.size(); ++f) {
        const fs::path& depth_file = seq.depth_files[f];
        std::string colour_name = depth_file.filename().string();
        colour_name.replace(0, 5, "c2d");  // depth_N.png -> c2d_N.png
        const PngImage colour = ReadColour(source / name / "c2d" / colour_name);
        const handtrack::DepthImage depth = ReadSequenceFrame(seq, f);
        const std::vector<uint8_t> hand = HandMaskFromColour(colour.samples, depth);
        const std::vector<uint8_t> object = ObjectMaskFromColour(colour.samples, depth, hand);
        bytes += WriteMask(MaskFileFor(depth_file, kHandMasks), w, h, hand);
        bytes += WriteMask(MaskFileFor(depth_file, kObjectMasks), w, h, object);
        const size_t n = seq.depth_files.size();
        for (int k = 0; k < kTiles; ++k)
          if (f == k * (n - 1) / (kTiles - 1)) tiles.push_back(OutlineTile(colour, hand, object));
      }
      // Append the row: 2h lines of kTiles tiles side by side.
      for (int y = 0; y < 2 * h; ++y)
        for (const auto& tile : tiles)
          picture.insert(picture.end(), tile.begin() + 3 * size_t(y) * w,
                         tile.begin() + 3 * size_t(y + 1) * w);
      fmt::print("{}: {} hand and object masks\n", name, seq.depth_files.size());
    }
    WritePng(dest / "mask_rule.png", kTiles * w, int(picture.size() / (3 * kTiles * w)), 3, 8,
             picture);
    fmt::print("{} bytes of masks, {}\n", bytes, (dest / "mask_rule.png").string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_hand_masks: %s\n", e.what());
    return 1;
  }
  return 0;
}
