// The pictures of a run (eval/pictures.h): which frames a gallery shows, and the GIF
// writer's files read back with giflib.
#include "eval/pictures.h"

#include <gif_lib.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "eval/frame_drawing.h"
#include "eval/gif_writer.h"
#include "test_files.h"

namespace handtrack::eval {
namespace {

using testing::ElementsAre;

// A run of n frames with error 10 + f mm at frame f (so the worst are the last).
SequenceRun RisingErrors(size_t n) {
  SequenceRun run;
  run.frames.resize(n);
  for (size_t f = 0; f < n; ++f) run.errors_mm.push_back(10.0 + f);
  return run;
}

std::vector<size_t> Frames(const std::vector<GalleryFrame>& g) {
  std::vector<size_t> frames;
  for (const GalleryFrame& x : g) frames.push_back(x.frame);
  return frames;
}

TEST(GalleryFrames, WorstFramesApartThenEvenlySpaced) {
  PictureOptions o;
  o.worst_frames = 3, o.worst_gap_frames = 10, o.even_frames_eval = 3;
  SequenceRun run = RisingErrors(100);
  run.errors_mm[5] = std::nullopt;  // unlabelled: never among the worst
  run.errors_mm[50] = 1000;
  const auto g = GalleryFrames(run, /*scored=*/true, o);
  // 50 first; then 99, 89 (98..90 are within 10 of 99); then 0, 50 (shown), 99 (shown).
  EXPECT_THAT(Frames(g), ElementsAre(50, 99, 89, 0));
  EXPECT_EQ(g[0].why, "worst 1");
  EXPECT_EQ(g[3].why, "even");
}

TEST(GalleryFrames, TrackShowsEvenlySpacedAndReinitialisations) {
  PictureOptions o;
  o.even_frames_track = 3, o.max_reinit_frames = 30;
  SequenceRun run;
  run.frames.resize(21);
  run.frames[7].reinitialised = run.frames[10].reinitialised = true;
  const auto g = GalleryFrames(run, /*scored=*/false, o);
  EXPECT_THAT(Frames(g), ElementsAre(0, 7, 10, 20));
  EXPECT_EQ(g[1].why, "re-init");
  EXPECT_EQ(g[2].why, "re-init");  // also an evenly spaced one
  // More re-initialisations than the cap: that many, evenly chosen among them.
  for (auto& f : run.frames) f.reinitialised = true;
  o.max_reinit_frames = 5;
  EXPECT_THAT(Frames(GalleryFrames(run, false, o)), ElementsAre(0, 5, 10, 15, 20));
}

TEST(GifWriter, FramesReadBackWithThePalette) {
  const testing_files::TempFolder folder("pictures_test");
  const auto file = folder.path() / "a.gif";
  {
    GifWriter gif(file, 8, 4, 10);
    cv::Mat frame(4, 8, CV_8UC3, cv::Scalar(100, 100, 100));
    gif.Add(frame);
    frame.at<cv::Vec3b>(1, 2) = kDrawingColours[2];
    gif.Add(frame);
    EXPECT_THROW(gif.Add(cv::Mat(3, 8, CV_8UC3)), std::invalid_argument);
    gif.Close();
  }
  int error = 0;
  GifFileType* gif = DGifOpenFileName(file.c_str(), &error);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK);
  EXPECT_EQ(gif->ImageCount, 2);
  EXPECT_EQ(gif->SWidth, 8);
  const GifColorType grey = gif->SColorMap->Colors[gif->SavedImages[0].RasterBits[0]];
  EXPECT_NEAR(grey.Red, 100, 4);  // 32 grey levels
  const GifColorType c = gif->SColorMap->Colors[gif->SavedImages[1].RasterBits[1 * 8 + 2]];
  EXPECT_EQ(c.Red, kDrawingColours[2][2]);
  EXPECT_EQ(c.Green, kDrawingColours[2][1]);
  EXPECT_EQ(c.Blue, kDrawingColours[2][0]);
  GraphicsControlBlock gcb;
  DGifSavedExtensionToGCB(gif, 1, &gcb);
  EXPECT_EQ(gcb.DelayTime, 10);
  DGifCloseFile(gif, &error);
  EXPECT_THROW(GifWriter(folder.path() / "no" / "such" / "b.gif", 8, 4, 10), std::runtime_error);
}

}  // namespace
}  // namespace handtrack::eval
