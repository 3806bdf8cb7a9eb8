#include "datasets/png_io.h"

#include <fmt/format.h>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "datasets/data_error.h"
#include "datasets/file_io.h"

namespace handtrack::datasets {
namespace {

constexpr size_t kMaxPixels = size_t{1} << 26;
constexpr bool kLittleEndian = std::endian::native == std::endian::little;

// libpng reports an error through OnError, which must not return: it keeps the message
// and jumps back to the setjmp of the function that called libpng.
struct ErrorState {
  char message[256] = "unknown error";
};

void OnError(png_structp png, png_const_charp message) {
  auto* state = static_cast<ErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

// Warnings (e.g. a bad CRC in an ancillary chunk, which libpng then skips) are not errors.
void OnWarning(png_structp, png_const_charp) {}

struct MemoryReader {
  const uint8_t* data;
  size_t size, position;
};

void ReadFromMemory(png_structp png, png_bytep out, size_t n) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (n > reader->size - reader->position) png_error(png, "truncated data");
  std::memcpy(out, reader->data + reader->position, n);
  reader->position += n;
}

// The calls into libpng. A longjmp out of libpng skips destructors, so no object with
// one lives in these functions; the buffers belong to the caller. False on a libpng
// error (its message is in the ErrorState).
bool DecodeWithLibpng(png_structp png, png_infop info, PngImage* image, std::vector<uint8_t>* bytes,
                      std::vector<png_bytep>* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  const int colour_type = png_get_color_type(png, info);
  if (colour_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour_type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
    png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_bit_depth(png, info) == 16 && kLittleEndian) png_set_swap(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  image->width = static_cast<int>(png_get_image_width(png, info));
  image->height = static_cast<int>(png_get_image_height(png, info));
  image->channels = png_get_channels(png, info);
  image->bit_depth = png_get_bit_depth(png, info);
  if (static_cast<size_t>(image->width) * image->height > kMaxPixels)
    png_error(png, "more than 2^26 pixels");
  const size_t row_bytes = png_get_rowbytes(png, info);
  // 16-bit rows go straight into the samples, 8-bit ones through `bytes`.
  png_bytep data;
  if (image->bit_depth == 16) {
    image->samples.resize(row_bytes / 2 * image->height);
    data = reinterpret_cast<png_bytep>(image->samples.data());
  } else {
    bytes->resize(row_bytes * image->height);
    data = bytes->data();
  }
  rows->resize(image->height);
  for (int v = 0; v < image->height; ++v) (*rows)[v] = data + v * row_bytes;
  png_read_image(png, rows->data());
  png_read_end(png, nullptr);
  return true;
}

bool EncodeWithLibpng(png_structp png, png_infop info, FILE* out, int width, int height,
                      int colour_type, int bit_depth, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, out);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  png_set_IHDR(png, info, width, height, bit_depth, colour_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (bit_depth == 16 && kLittleEndian) png_set_swap(png);
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}

}  // namespace

std::string PngImage::Describe() const {
  return fmt::format("{}-bit unsigned with {} channel{}", bit_depth, channels,
                     channels == 1 ? "" : "s");
}

PngImage DecodePng(std::span<const uint8_t> bytes, const std::string& source_name) {
  ErrorState error;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, OnError, OnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  struct Release {
    png_structp* png;
    png_infop* info;
    ~Release() { png_destroy_read_struct(png, info, nullptr); }
  } release{&png, &info};
  if (!info) throw DataError(fmt::format("{}: cannot decode image: out of memory", source_name));
  MemoryReader reader{bytes.data(), bytes.size(), 0};
  png_set_read_fn(png, &reader, ReadFromMemory);
  PngImage image;
  std::vector<uint8_t> row_bytes;
  std::vector<png_bytep> rows;
  if (!DecodeWithLibpng(png, info, &image, &row_bytes, &rows)) {
    throw DataError(fmt::format("{}: cannot decode image: {}", source_name, error.message));
  }
  if (image.bit_depth == 8) image.samples.assign(row_bytes.begin(), row_bytes.end());
  return image;
}

void WritePng(const std::filesystem::path& file, int width, int height, int channels, int bit_depth,
              std::span<const uint16_t> samples) {
  if (width <= 0 || height <= 0 || (channels != 1 && channels != 3) ||
      (bit_depth != 8 && bit_depth != 16)) {
    throw DataError(fmt::format("{}: cannot write a {}x{} PNG of {} {}-bit channel(s)",
                                file.string(), width, height, channels, bit_depth));
  }
  const size_t row_samples = static_cast<size_t>(width) * channels;
  if (samples.size() != row_samples * height) {
    throw DataError(fmt::format("{}: {} samples for a {}x{} PNG of {} channel(s)", file.string(),
                                samples.size(), width, height, channels));
  }
  std::vector<uint8_t> bytes;
  png_bytep data;
  size_t row_bytes = row_samples * 2;
  if (bit_depth == 8) {
    bytes.resize(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) {
      if (samples[i] > 255)
        throw DataError(
            fmt::format("{}: sample {} is {}, above 8 bits", file.string(), i, samples[i]));
      bytes[i] = static_cast<uint8_t>(samples[i]);
    }
    data = bytes.data(), row_bytes = row_samples;
  } else {
    // libpng only reads the rows.
    data = reinterpret_cast<png_bytep>(const_cast<uint16_t*>(samples.data()));
  }
  std::vector<png_bytep> rows(height);
  for (int v = 0; v < height; ++v) rows[v] = data + v * row_bytes;

  AtomicFile atomic(file);
  FILE* out = std::fopen(atomic.temp_path().c_str(), "wb");
  if (!out) throw DataError(fmt::format("{}: cannot open for writing", file.string()));
  ErrorState error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, OnError, OnWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const bool created = info != nullptr;
  const bool encoded =
      created && EncodeWithLibpng(png, info, out, width, height,
                                  channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB,
                                  bit_depth, rows.data());
  png_destroy_write_struct(&png, &info);
  const bool closed = std::fclose(out) == 0;
  if (!encoded) {
    throw DataError(fmt::format("{}: cannot write PNG: {}", file.string(),
                                created ? error.message : "out of memory"));
  }
  if (!closed) throw DataError(fmt::format("{}: cannot write PNG (disk full?)", file.string()));
  atomic.Commit();
}

void WriteBgrPng(const std::filesystem::path& file, int width, int height, const uint8_t* bgr,
                 size_t stride) {
  std::vector<uint16_t> rgb(static_cast<size_t>(std::max(width, 0)) * std::max(height, 0) * 3);
  for (int v = 0; v < height; ++v) {
    const uint8_t* row = bgr + v * stride;
    uint16_t* out = &rgb[static_cast<size_t>(v) * width * 3];
    for (int u = 0; u < width; ++u) {
      out[3 * u] = row[3 * u + 2], out[3 * u + 1] = row[3 * u + 1], out[3 * u + 2] = row[3 * u];
    }
  }
  WritePng(file, width, height, 3, 8, rgb);
}

}  // namespace handtrack::datasets
