// Animated GIFs through giflib (Debian's libgif-dev): pictures drawn by frame_drawing.h
// with antialiasing off, so that each pixel is a grey level or one of kDrawingColours and
// one fixed palette holds them all: no colour quantisation, and the same frames give the
// same bytes. The animation loops forever.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

#include "datasets/file_io.h"

struct GifFileType;

namespace handtrack::eval {

class GifWriter {
 public:
  // Opens `file` (written atomically: its temporary file until Close) for frames of width x height
  // shown delay_cs hundredths of a second each. Throws std::runtime_error naming the file when it
  // cannot be written.
  GifWriter(const std::filesystem::path& file, int width, int height, int delay_cs);
  ~GifWriter();  // without Close: closes and removes the temporary file, `file` untouched
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  // A BGR frame of the size given. Grey pixels keep 5 bits of their level; any other colour
  // becomes the nearest of kDrawingColours. Throws std::invalid_argument on a wrong size.
  void Add(const cv::Mat& bgr);
  // Writes the trailer; throws std::runtime_error naming the file on an error.
  void Close();

 private:
  void WriteHeader();  // the palette, the screen and the loop extension
  void Check(int status, const char* what);

  std::filesystem::path file_;
  datasets::AtomicFile atomic_;
  int width_, height_, delay_cs_;
  GifFileType* gif_ = nullptr;
};

}  // namespace handtrack::eval
