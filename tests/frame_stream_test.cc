// The frame stream of the evaluation (eval/frame_stream.h) and the thread pool's helpers
// (eval/parallel.h): frames arrive in order and intact whoever decodes them, and a bad
// frame's error arrives at that frame.
#include "eval/frame_stream.h"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "datasets/camera_file.h"
#include "datasets/depth_png.h"
#include "datasets/dexter_reader.h"
#include "datasets/label_axes.h"
#include "datasets/label_text.h"
#include "eval/parallel.h"
#include "test_files.h"

namespace handtrack::eval {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;
using testing_files::TempFolder;
using testing_files::TinyCamera;

// A sequence of `n` frames whose every pixel holds 100 + the frame's index.
datasets::Sequence WriteSequence(const TempFolder& folder, int n) {
  const CameraIntrinsics cam = TinyCamera();
  datasets::WriteCameraJson(folder.path() / "camera.json", cam);
  const fs::path dir = folder.path() / "seq" / "tof" / "depth";
  fs::create_directories(dir);
  for (int i = 0; i < n; ++i) {
    datasets::WriteDepthPng(dir / ("depth_" + std::to_string(i) + ".png"), cam.width, cam.height,
                            std::vector<uint16_t>(cam.width * cam.height, 100 + i));
  }
  fs::create_directories(folder.path() / "seq" / "annotations");
  datasets::WritePos3D(folder.path() / "seq" / "annotations" / "Pos3D.txt",
                       std::vector<datasets::LabelFrame>(n));
  return datasets::ReadSequence(folder.path(), "seq");
}

constexpr int kFrames = datasets::kAxisCheckFrames + 20;

TEST(FrameStream, FramesInOrderWithoutHelpers) {
  const TempFolder folder("frame_stream_test");
  FrameStream stream(WriteSequence(folder, kFrames));
  ASSERT_EQ(stream.size(), static_cast<size_t>(kFrames));
  for (int i = 0; i < kFrames; ++i) EXPECT_EQ(stream.Next().at(3, 4), 100.f + i) << i;
}

TEST(FrameStream, HelpersDecodeAheadAtMostMaxAhead) {
  const TempFolder folder("frame_stream_test");
  FrameStream stream(WriteSequence(folder, kFrames), /*max_ahead=*/3);
  EXPECT_TRUE(stream.DecodeAhead());
  EXPECT_TRUE(stream.DecodeAhead());
  EXPECT_TRUE(stream.DecodeAhead());
  EXPECT_FALSE(stream.DecodeAhead());  // three waiting
  EXPECT_EQ(stream.Next().at(0, 0), 100.f);
  EXPECT_TRUE(stream.DecodeAhead());  // room for one more: frame 3
  for (int i = 1; i < kFrames; ++i) EXPECT_EQ(stream.Next().at(0, 0), 100.f + i) << i;
  EXPECT_FALSE(stream.DecodeAhead());  // none left
}

TEST(FrameStream, ConcurrentHelpersChangeNothing) {
  const TempFolder folder("frame_stream_test");
  FrameStream stream(WriteSequence(folder, kFrames), /*max_ahead=*/4);
  std::atomic<bool> done{false};
  std::vector<std::thread> helpers;
  for (int h = 0; h < 2; ++h) {
    helpers.emplace_back([&] {
      while (!done) stream.DecodeAhead();
    });
  }
  for (int i = 0; i < kFrames; ++i) {
    const DepthImage frame = stream.Next();
    EXPECT_EQ(frame.at(0, 0), 100.f + i) << i;
    EXPECT_EQ(frame.at(31, 23), 100.f + i) << i;
  }
  done = true;
  for (std::thread& t : helpers) t.join();
}

TEST(FrameStream, BadFrameThrowsAtThatFrameEvenWhenAHelperDecodedIt) {
  const TempFolder folder("frame_stream_test");
  datasets::Sequence seq = WriteSequence(folder, kFrames);
  const int bad = kFrames - 2;
  folder.Write(seq.depth_files[bad], "not a png");
  FrameStream stream(std::move(seq));
  for (int i = 0; i < bad; ++i) {
    stream.DecodeAhead();
    EXPECT_EQ(stream.Next().at(0, 0), 100.f + i);
  }
  EXPECT_TRUE(stream.DecodeAhead());  // the bad frame: the error is kept for Next()
  const std::string message = testing_files::DataErrorOf([&] { stream.Next(); });
  EXPECT_THAT(message, HasSubstr(fmt::format("sequence seq frame {}", bad)));
  EXPECT_THAT(message, HasSubstr(stream.sequence().depth_files[bad].string()));
  EXPECT_EQ(stream.Next().at(0, 0), 100.f + bad + 1);
}

TEST(RunParallel, IdleThreadsHelpUntilEveryJobHasFinished) {
  std::atomic<int> finished{0}, helped_while_running{0};
  RunParallel(
      2, 2,
      [&](int job) {
        // Job 1 waits until the other thread, done with job 0, has helped.
        if (job == 1) {
          while (helped_while_running == 0) std::this_thread::yield();
        }
        ++finished;
      },
      [&] {
        if (finished < 2) ++helped_while_running;
        return true;
      });
  EXPECT_EQ(finished, 2);
  EXPECT_GT(helped_while_running, 0);
}

TEST(RunParallel, AJobsErrorIsRethrownAfterAllHaveRun) {
  std::atomic<int> ran{0};
  EXPECT_THROW(RunParallel(
                   5, 2,
                   [&](int job) {
                     ++ran;
                     if (job == 1) throw std::runtime_error("job 1");
                   },
                   [] { return false; }),
               std::runtime_error);
  EXPECT_EQ(ran, 5);
}

}  // namespace
}  // namespace handtrack::eval
