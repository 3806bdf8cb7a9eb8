#include "eval/gif_writer.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <gif_lib.h>
#include <unistd.h>

#include <array>
#include <stdexcept>
#include <vector>

#include "eval/frame_drawing.h"

namespace handtrack::eval {
namespace {

// Palette: 0..31 grey (level 8i + 4), then kDrawingColours; the rest unused (black). 32
// grey levels, not 128: on noisy depth (time-of-flight noise) fewer levels make the LZW
// code runs longer (synthdexter: 3.9 MB a sequence with 128 levels, 1.6 MB with 32), and
// the steps still show the hand's shape.
constexpr int kGreyLevels = 32;
constexpr int kGreyStep = 256 / kGreyLevels;

GifByteType PaletteIndex(const cv::Vec3b& bgr) {
  if (bgr[0] == bgr[1] && bgr[1] == bgr[2]) return static_cast<GifByteType>(bgr[0] / kGreyStep);
  int best = 0, best_distance = 1 << 30;
  for (size_t k = 0; k < kDrawingColours.size(); ++k) {
    int distance = 0;
    for (int c = 0; c < 3; ++c) {
      const int diff = int(bgr[c]) - int(kDrawingColours[k][c]);
      distance += diff * diff;
    }
    if (distance < best_distance) best = static_cast<int>(k), best_distance = distance;
  }
  return static_cast<GifByteType>(kGreyLevels + best);
}

}  // namespace

GifWriter::GifWriter(const std::filesystem::path& file, int width, int height, int delay_cs)
    : file_(file), atomic_(file), width_(width), height_(height), delay_cs_(delay_cs) {
  int error = 0;
  // Our own descriptor: EGifOpenFileName would create the file readable by its owner only.
  const int fd = open(atomic_.temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (fd < 0) {
    throw std::runtime_error(fmt::format("{}: cannot open for writing", file.string()));
  }
  gif_ = EGifOpenFileHandle(fd, &error);  // owns fd from here
  if (!gif_) {
    close(fd);
    throw std::runtime_error(
        fmt::format("{}: cannot open for writing: {}", file.string(), GifErrorString(error)));
  }
  try {
    WriteHeader();
  } catch (...) {
    EGifCloseFile(gif_, &error);  // the destructor does not run when the constructor throws
    gif_ = nullptr;
    throw;
  }
}

void GifWriter::WriteHeader() {
  ColorMapObject* palette = GifMakeMapObject(256, nullptr);
  if (!palette) throw std::runtime_error(fmt::format("{}: out of memory", file_.string()));
  for (int i = 0; i < 256; ++i) palette->Colors[i] = {0, 0, 0};
  for (int i = 0; i < kGreyLevels; ++i) {
    const auto g = static_cast<GifByteType>(kGreyStep * i + kGreyStep / 2);
    palette->Colors[i] = {g, g, g};
  }
  for (size_t k = 0; k < kDrawingColours.size(); ++k) {
    const cv::Vec3b& c = kDrawingColours[k];  // BGR
    palette->Colors[kGreyLevels + k] = {c[2], c[1], c[0]};
  }
  EGifSetGifVersion(gif_, /*gif89=*/true);  // for the loop and delay extensions
  const int status = EGifPutScreenDesc(gif_, width_, height_, 8, 0, palette);
  GifFreeMapObject(palette);
  Check(status, "screen descriptor");
  // The Netscape extension: loop forever.
  Check(EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE), "loop extension");
  Check(EGifPutExtensionBlock(gif_, 11, "NETSCAPE2.0"), "loop extension");
  const unsigned char loop[3] = {1, 0, 0};
  Check(EGifPutExtensionBlock(gif_, 3, loop), "loop extension");
  Check(EGifPutExtensionTrailer(gif_), "loop extension");
}

GifWriter::~GifWriter() {
  if (gif_) {
    int error = 0;
    EGifCloseFile(gif_, &error);
  }
}

void GifWriter::Check(int status, const char* what) {
  if (status == GIF_OK) return;
  const int error = gif_ ? gif_->Error : 0;
  throw std::runtime_error(
      fmt::format("{}: cannot write the {}: {}", file_.string(), what, GifErrorString(error)));
}

void GifWriter::Add(const cv::Mat& bgr) {
  if (bgr.cols != width_ || bgr.rows != height_ || bgr.type() != CV_8UC3) {
    throw std::invalid_argument(fmt::format("{}: frame of {}x{} for an animation of {}x{}",
                                            file_.string(), bgr.cols, bgr.rows, width_, height_));
  }
  GraphicsControlBlock gcb{};
  gcb.DisposalMode = DISPOSE_DO_NOT;
  gcb.UserInputFlag = false;
  gcb.DelayTime = delay_cs_;
  gcb.TransparentColor = NO_TRANSPARENT_COLOR;
  GifByteType extension[4];
  EGifGCBToExtension(&gcb, extension);
  Check(EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, 4, extension), "frame delay");
  Check(EGifPutImageDesc(gif_, 0, 0, width_, height_, /*Interlace=*/false, nullptr),
        "image descriptor");
  std::vector<GifPixelType> row(width_);
  for (int v = 0; v < height_; ++v) {
    const cv::Vec3b* in = bgr.ptr<cv::Vec3b>(v);
    for (int u = 0; u < width_; ++u) row[u] = PaletteIndex(in[u]);
    Check(EGifPutLine(gif_, row.data(), width_), "image");
  }
}

void GifWriter::Close() {
  int error = 0;
  GifFileType* gif = gif_;
  gif_ = nullptr;
  if (EGifCloseFile(gif, &error) != GIF_OK) {
    throw std::runtime_error(
        fmt::format("{}: cannot finish the file: {}", file_.string(), GifErrorString(error)));
  }
  atomic_.Commit();
}

}  // namespace handtrack::eval
