// PNG reading and writing through libpng (datasets/png_io.h): round trips, and errors
// that name the image and what is wrong.
#include "datasets/png_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "datasets/data_error.h"
#include "test_files.h"

namespace handtrack::datasets {
namespace {

using testing::HasSubstr;
using testing_files::DataErrorOf;
using testing_files::ReadText;

std::span<const uint8_t> AsBytes(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

TEST(PngIo, RoundTripsEveryWrittenFormat) {
  const testing_files::TempFolder folder("png_io_test");
  for (const int channels : {1, 3}) {
    for (const int bit_depth : {8, 16}) {
      SCOPED_TRACE(testing::Message() << channels << " channel(s), " << bit_depth << " bits");
      const int w = 7, h = 5;
      std::vector<uint16_t> samples(w * h * channels);
      for (size_t i = 0; i < samples.size(); ++i)
        samples[i] = static_cast<uint16_t>((i * 2654435761u) % (bit_depth == 8 ? 256 : 65536));
      const auto file = folder.path() / "image.png";
      WritePng(file, w, h, channels, bit_depth, samples);
      const std::string bytes = ReadText(file);
      const PngImage image = DecodePng(AsBytes(bytes), "image");
      EXPECT_EQ(image.width, w);
      EXPECT_EQ(image.height, h);
      EXPECT_EQ(image.channels, channels);
      EXPECT_EQ(image.bit_depth, bit_depth);
      EXPECT_EQ(image.samples, samples);
    }
  }
}

TEST(PngIo, BgrPixelsAreWrittenAsRgb) {
  const testing_files::TempFolder folder("png_io_test");
  // Two pixels per row and a padded stride of 8 bytes, as a cv::Mat row may have.
  const std::vector<uint8_t> bgr = {1, 2, 3, 4, 5, 6, 0, 0, 7, 8, 9, 10, 11, 12, 0, 0};
  const auto file = folder.path() / "bgr.png";
  WriteBgrPng(file, 2, 2, bgr.data(), 8);
  const std::string bytes = ReadText(file);
  EXPECT_EQ(DecodePng(AsBytes(bytes), "bgr").samples,
            (std::vector<uint16_t>{3, 2, 1, 6, 5, 4, 9, 8, 7, 12, 11, 10}));
}

TEST(PngIo, BadInputNamesTheImageAndTheProblem) {
  const testing_files::TempFolder folder("png_io_test");
  const auto file = folder.path() / "good.png";
  WritePng(file, 32, 24, 1, 16, std::vector<uint16_t>(32 * 24, 700));
  const std::string png = ReadText(file);
  EXPECT_THAT(DataErrorOf([&] { DecodePng(AsBytes(png.substr(0, png.size() - 20)), "cut"); }),
              HasSubstr("cut: cannot decode image: truncated data"));
  EXPECT_THAT(DataErrorOf([&] { DecodePng(AsBytes("not a png at all"), "text"); }),
              HasSubstr("text: cannot decode image: "));
  std::string bad_crc = png;
  bad_crc[29] ^= 1;  // the IHDR chunk's CRC
  EXPECT_THAT(DataErrorOf([&] { DecodePng(AsBytes(bad_crc), "crc"); }),
              HasSubstr("crc: cannot decode image: IHDR: CRC error"));
}

TEST(PngIo, WriteRefusesWhatItCannotWrite) {
  const testing_files::TempFolder folder("png_io_test");
  const auto file = folder.path() / "x.png";
  EXPECT_THAT(DataErrorOf([&] { WritePng(file, 2, 2, 2, 8, std::vector<uint16_t>(8)); }),
              HasSubstr("2 8-bit channel(s)"));
  EXPECT_THAT(DataErrorOf([&] { WritePng(file, 2, 2, 1, 8, std::vector<uint16_t>(3)); }),
              HasSubstr("3 samples for a 2x2 PNG"));
  EXPECT_THAT(DataErrorOf([&] { WritePng(file, 1, 1, 1, 8, std::vector<uint16_t>{256}); }),
              HasSubstr("above 8 bits"));
  EXPECT_THAT(DataErrorOf([&] {
                WritePng(folder.path() / "no" / "such" / "folder.png", 1, 1, 1, 8, {{0}});
              }),
              HasSubstr("cannot open for writing"));
}

}  // namespace
}  // namespace handtrack::datasets
