// The handtrack program on bad input: each case runs the real binary on a tiny dataset
// written to a temporary folder, with one thing broken, and checks the exit code and what
// it says on stderr (the file, the frame and the problem), and that it did not crash.
// Also: `eval --write-predictions` then `score` on the same data give the same numbers,
// and `score` on labels without depth and on bad prediction files.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "datasets/camera_file.h"
#include "datasets/depth_png.h"
#include "datasets/label_text.h"
#include "datasets/png_io.h"
#include "test_files.h"

extern char** environ;

namespace handtrack {
namespace {

namespace fs = std::filesystem;
using datasets::LabelFrame;
using testing::HasSubstr;
using testing::Not;

struct RunResult {
  int exit_code = -1;  // when the program exited
  int signal = 0;      // when a signal ended it
  std::string out, err;
};

using testing_files::ReadText;
using testing_files::TinyCamera;

class CliTest : public testing::Test {
 protected:
  void SetUp() override { fs::create_directories(data_); }

  // Runs build/eval/handtrack with `args`, stdout and stderr captured.
  RunResult Run(std::vector<std::string> args) {
    args.insert(args.begin(), HT_HANDTRACK_BINARY);
    const fs::path out_file = dir_ / "stdout.txt", err_file = dir_ / "stderr.txt";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    RunResult result;
    if (spawned != 0) {
      ADD_FAILURE() << "cannot start " << args[0];
      return result;
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
    result.out = ReadText(out_file);
    result.err = ReadText(err_file);
    return result;
  }

  RunResult Eval(std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"eval", "--data", data_.string(), "--out", Out().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return Run(args);
  }

  fs::path Out() const { return dir_ / "out"; }
  fs::path DepthDir() const { return data_ / "seq" / "tof" / "depth"; }
  fs::path DepthFile(int i) const { return DepthDir() / ("depth_" + std::to_string(i) + ".png"); }
  fs::path LabelFile() const { return data_ / "seq" / "annotations" / "Pos3D.txt"; }

  // A valid dataset: camera.json, one sequence "seq" of `frames` frames, each a 300 mm
  // block in the middle of the image, and labels on it.
  void MakeDataset(int frames) {
    const CameraIntrinsics cam = TinyCamera();
    datasets::WriteCameraJson(data_ / "camera.json", cam);
    fs::create_directories(DepthDir());
    fs::create_directories(LabelFile().parent_path());
    std::vector<uint16_t> raw(cam.width * cam.height, 0);
    for (int v = 4; v < 20; ++v)
      for (int u = 10; u < 22; ++u) raw[v * cam.width + u] = 300;
    for (int i = 0; i < frames; ++i)
      datasets::WriteDepthPng(DepthFile(i), cam.width, cam.height, raw);
    LabelFrame label;
    for (int i = 0; i < datasets::kNumLabelPoints; ++i) {
      label.point_mm[i] = {-20.0 + 8 * i, -30.0, 300};
      label.valid[i] = true;
    }
    datasets::WritePos3D(LabelFile(), std::vector<LabelFrame>(frames, label));
  }

  // Replaces line `line` (1-based) of the label file.
  void SetLabelLine(int line, const std::string& text) {
    std::stringstream in(ReadText(LabelFile()));
    std::string content, l;
    for (int n = 1; std::getline(in, l); ++n) content += (n == line ? text : l) + "\n";
    std::ofstream(LabelFile(), std::ios::binary) << content;
  }

  fs::path WriteFile(const fs::path& file, const std::string& bytes) {
    return folder_.Write(file, bytes);
  }

  const testing_files::TempFolder folder_{"cli_test"};
  const fs::path dir_ = folder_.path(), data_ = dir_ / "data";
};

// An error the program reports: exit code 1, no crash and no sanitizer report, and each
// of `parts` on stderr.
void ExpectReportedError(const RunResult& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("error: "));
  for (const std::string& part : parts) EXPECT_THAT(r.err, HasSubstr(part));
  for (const char* crash : {"Sanitizer", "runtime error", "terminate called", "Aborted"}) {
    EXPECT_THAT(r.err, Not(HasSubstr(crash)));
  }
}

// time-two-hands: a two-hand set and its hands alone, three sequences of the same frames:
// the medians and the ratio written, and a hand alone with a frame fewer an error naming it.
TEST_F(CliTest, TimeTwoHandsTimesBothAgainstEachHandAlone) {
  const CameraIntrinsics cam = TinyCamera();
  std::vector<uint16_t> raw(cam.width * cam.height, 0);
  for (int v = 4; v < 20; ++v)
    for (int u = 4; u < 28; ++u) raw[v * cam.width + u] = 300;
  const fs::path two = dir_ / "two", alone = dir_ / "alone";
  auto write_sequence = [&](const fs::path& root, const std::string& name, int frames) {
    fs::create_directories(root / name / "tof" / "depth");
    datasets::WriteCameraJson(root / "camera.json", cam);
    for (int i = 0; i < frames; ++i)
      datasets::WriteDepthPng(
          root / name / "tof" / "depth" / ("depth_" + std::to_string(i) + ".png"), cam.width,
          cam.height, raw);
  };
  write_sequence(two, "s", 3);
  write_sequence(alone, "s_right", 3);
  write_sequence(alone, "s_left", 3);
  const fs::path two_config = WriteFile("two.json", R"({"hands": {"count": 2}})");
  const fs::path right = WriteFile("right.json", R"({"hands": {"side": "right"}})");
  const fs::path left = WriteFile("left.json", R"({"hands": {"side": "left"}})");
  const fs::path out = dir_ / "paired.json";
  auto time = [&]() {
    return Run({"time-two-hands", "--data", two.string(), "--alone", alone.string(), "--config",
                two_config.string(), "--right-config", right.string(), "--left-config",
                left.string(), "--out", out.string()});
  };
  const RunResult r = time();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("ratio"));
  EXPECT_THAT(r.err, HasSubstr("[time-two-hands] s: 3 frames"));
  const nlohmann::json j = nlohmann::json::parse(ReadText(out));
  EXPECT_EQ(j["two_hands_frames"], 3);
  EXPECT_EQ(j["one_hand_frames"], 6);  // each frame of s_right and of s_left
  EXPECT_GT(j["two_hands_median_ms"].get<double>(), 0);
  EXPECT_NEAR(j["ratio"].get<double>(),
              j["two_hands_median_ms"].get<double>() / j["one_hand_median_ms"].get<double>(),
              1e-12);
  // Two single-hand trackers: each frame's right alone plus its left alone.
  EXPECT_GT(j["both_alone_median_ms"].get<double>(), 0);
  EXPECT_NEAR(j["both_alone_ratio"].get<double>(),
              j["both_alone_median_ms"].get<double>() / j["one_hand_median_ms"].get<double>(),
              1e-12);
  for (const char* who : {"two_hands", "alone_either_hand"}) {
    const double share = j["recovery_tried_share"][who].get<double>();
    EXPECT_TRUE(share >= 0 && share <= 1) << who << " " << share;
  }
  EXPECT_EQ(j["sequences"][0]["frames"], 3);
  EXPECT_TRUE(j["sequences"][0].contains("both_alone_median_ms"));
  EXPECT_EQ(j["two_hands"]["config"]["hands"]["count"], 2);
  EXPECT_EQ(j["alone"]["left_config"]["hands"]["side"], "left");
  fs::remove(alone / "s_left" / "tof" / "depth" / "depth_2.png");
  ExpectReportedError(time(), {"s_left", "2 frames", "has 3"});
}

// A command-line usage error (CLI11's own exit codes, 100 and up).
void ExpectUsageError(const RunResult& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.signal, 0) << r.err;
  EXPECT_GE(r.exit_code, 100) << r.err;
  for (const std::string& part : parts) EXPECT_THAT(r.err, HasSubstr(part));
}

TEST_F(CliTest, HelpListsTheSubcommands) {
  const RunResult r = Run({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* sub :
       {"synth", "eval", "score", "track", "regress", "ablate", "sweep", "merge", "time-two-hands"})
    EXPECT_THAT(r.out, HasSubstr(sub));
  const RunResult e = Run({"eval", "--help"});
  EXPECT_EQ(e.exit_code, 0);
  EXPECT_THAT(e.out, HasSubstr("--data"));
  const RunResult t = Run({"track", "--help"});
  EXPECT_EQ(t.exit_code, 0);
  EXPECT_THAT(t.out, HasSubstr("--max-frames"));
}

// The lines of a text file.
std::vector<std::string> Lines(const fs::path& file) {
  std::stringstream in(ReadText(file));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// A line of the prediction format: five fingertips, x y z each, whitespace-separated.
void ExpectPredictionLine(const std::string& line) {
  std::stringstream in(line);
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  EXPECT_TRUE(in.eof()) << line;
  EXPECT_EQ(values.size(), 15u) << line;
  for (double v : values) EXPECT_TRUE(std::isfinite(v)) << line;
}

// What track writes for one sequence of `frames` frames.
void ExpectTrackOutputs(const fs::path& out, const std::string& seq, int frames) {
  const std::vector<std::string> predictions =
      Lines(out / "predictions" / "tracker" / (seq + ".txt"));
  ASSERT_EQ(predictions.size(), static_cast<size_t>(frames));
  for (const std::string& line : predictions) ExpectPredictionLine(line);
  const std::vector<std::string> diagnostics = Lines(out / "diagnostics.csv");
  ASSERT_EQ(diagnostics.size(), static_cast<size_t>(frames) + 1);
  EXPECT_EQ(
      diagnostics[0],
      "sequence,frame,lost,recovery_tried,reinitialised,silhouette_iou,mask_iou,visible_mask_iou,"
      "iterations,preprocess_ms,optimize_ms,frame_ms,alarms");
  EXPECT_THAT(diagnostics[1], testing::StartsWith(seq + ",0,"));
  const std::vector<std::string> poses = Lines(out / "poses" / "tracker" / (seq + ".csv"));
  ASSERT_EQ(poses.size(), static_cast<size_t>(frames) + 1);
  EXPECT_THAT(poses[0], testing::StartsWith("frame,scale_length,scale_width,scale_depth,"
                                            "scale_sigma,scale_fingers,tx_mm,"));
  EXPECT_EQ(std::count(poses[1].begin(), poses[1].end(), ','), 31) << poses[1];
  const std::string report = ReadText(out / "report.md");
  EXPECT_THAT(report, HasSubstr("| " + seq + " | " + std::to_string(frames) + " |"));
  EXPECT_THAT(report, HasSubstr("pictures/" + seq + "_gallery.png"));
  EXPECT_THAT(ReadText(out / "summary.json"), HasSubstr("\"labels\": false"));
  EXPECT_TRUE(fs::exists(out / "pictures" / (seq + "_gallery.png")));
  EXPECT_THAT(ReadText(out / "pictures" / (seq + ".gif")), testing::StartsWith("GIF89a"));
}

// The fixture itself is fine: each failure below comes from what the test broke.
TEST_F(CliTest, ValidDatasetRuns) {
  MakeDataset(3);
  const RunResult r = Eval();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("error")));
  EXPECT_TRUE(fs::exists(Out() / "summary.json"));
}

// A recording in the Dexter 1 layout without labels: track runs it, eval says to use track.
TEST_F(CliTest, TrackOnAFolderWithoutLabels) {
  MakeDataset(5);
  fs::remove_all(LabelFile().parent_path());
  const RunResult r = Run({"track", "--data", data_.string(), "--out", Out().string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("[tracker] seq"));  // the progress line
  EXPECT_THAT(r.out, HasSubstr("seq: 5 frames, "));
  ExpectTrackOutputs(Out(), "seq", 5);
}

TEST_F(CliTest, TrackOnAPlainFolderOfDepthPngs) {
  MakeDataset(4);
  const fs::path plain = dir_ / "recording";
  fs::create_directories(plain);
  for (int i = 0; i < 4; ++i) fs::copy_file(DepthFile(i), plain / DepthFile(i).filename());
  fs::copy_file(data_ / "camera.json", plain / "camera.json");
  const RunResult r = Run({"track", "--data", plain.string(), "--out", Out().string(),
                           "--max-frames", "3", "--no-pictures"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Lines(Out() / "predictions" / "tracker" / "recording.txt").size(), 3u);
  EXPECT_FALSE(fs::exists(Out() / "pictures"));
  // Without its camera.json a folder of PNGs says nothing of its sensor.
  fs::remove(plain / "camera.json");
  ExpectReportedError(Run({"track", "--data", plain.string(), "--out", Out().string()}),
                      {plain.string() + ": a plain folder of depth PNGs needs a camera.json"});
}

TEST_F(CliTest, TrackOnAFolderWithoutDepth) {
  fs::create_directories(data_ / "not_a_sequence");
  ExpectReportedError(Run({"track", "--data", data_.string(), "--out", Out().string()}),
                      {data_.string() + ": no depth frames"});
}

TEST_F(CliTest, EvalWithoutLabelsPointsToTrack) {
  MakeDataset(3);
  fs::remove(LabelFile());
  const RunResult r = Eval();
  ExpectReportedError(r, {"sequence seq: no labels (" + LabelFile().string() + " does not exist)",
                          "use handtrack track --data " + data_.string()});
  EXPECT_THAT(r.err, Not(HasSubstr("[tracker]")));  // before the run
  // A plain folder of depth frames: no labels either.
  const fs::path plain = dir_ / "plain";
  fs::create_directories(plain);
  fs::copy_file(DepthFile(0), plain / "depth_0.png");
  ExpectReportedError(
      Run({"eval", "--data", plain.string(), "--out", Out().string()}),
      {plain.string() + ": a plain folder of depth frames, with no labels", "handtrack track"});
}

// eval draws a gallery and an animation per sequence and links them from report.md.
TEST_F(CliTest, EvalWritesPictures) {
  MakeDataset(6);
  const RunResult r = Eval();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(Out() / "pictures" / "seq_gallery.png"));
  EXPECT_THAT(ReadText(Out() / "pictures" / "seq.gif"), testing::StartsWith("GIF89a"));
  const std::string report = ReadText(Out() / "report.md");
  EXPECT_THAT(report, HasSubstr("## Pictures"));
  EXPECT_THAT(report, HasSubstr("(pictures/seq_gallery.png)"));
  EXPECT_THAT(report, HasSubstr("(pictures/seq.gif)"));
  ASSERT_EQ(Eval({"--no-pictures", "--sequences", "seq"}).exit_code, 0);
}

TEST_F(CliTest, CorruptPng) {
  MakeDataset(3);
  std::mt19937 rng(3);
  std::string noise(400, '\0');
  for (char& c : noise) c = static_cast<char>(rng());
  WriteFile(DepthFile(1), noise);
  ExpectReportedError(Eval(), {"sequence seq frame 1: " + DepthFile(1).string() +
                               ": cannot decode image: not a PNG"});
}

TEST_F(CliTest, TruncatedPng) {
  MakeDataset(3);
  const std::string png = ReadText(DepthFile(2));
  WriteFile(DepthFile(2), png.substr(0, png.size() / 2));
  ExpectReportedError(Eval(), {"sequence seq frame 2: " + DepthFile(2).string() +
                               ": cannot decode image: truncated data"});
}

TEST_F(CliTest, EmptyPngFile) {
  MakeDataset(3);
  WriteFile(DepthFile(0), "");
  ExpectReportedError(Eval(), {"sequence seq frame 0: " + DepthFile(0).string() +
                               ": cannot decode image: the file is empty"});
}

TEST_F(CliTest, EightBitPng) {
  MakeDataset(3);
  datasets::WritePng(DepthFile(1), 32, 24, 1, 8, std::vector<uint16_t>(32 * 24, 100));
  ExpectReportedError(Eval(), {"sequence seq frame 1: " + DepthFile(1).string() +
                               ": expected 16-bit single-channel depth, got 8-bit unsigned "
                               "with 1 channel"});
}

TEST_F(CliTest, ColourPng) {
  MakeDataset(3);
  datasets::WritePng(DepthFile(0), 32, 24, 3, 8, std::vector<uint16_t>(32 * 24 * 3, 2));
  ExpectReportedError(Eval(), {"sequence seq frame 0: " + DepthFile(0).string() +
                               ": expected 16-bit single-channel depth, got 8-bit unsigned "
                               "with 3 channels"});
}

TEST_F(CliTest, WrongImageSize) {
  MakeDataset(3);
  datasets::WriteDepthPng(DepthFile(2), 16, 12, std::vector<uint16_t>(16 * 12, 300));
  ExpectReportedError(Eval(), {"sequence seq frame 2: " + DepthFile(2).string() +
                               ": image is 16x12 but the camera is 32x24"});
}

TEST_F(CliTest, MissingFrameInNumberedRunWarnsAndRuns) {
  MakeDataset(4);
  fs::remove(DepthFile(2));
  const RunResult r = Eval();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: sequence seq: 1 frame number(s) missing in " +
                               DepthDir().string() + ": 2; frames are taken in sorted order"));
  // Three depth frames, four label frames: the common prefix, also with a warning.
  EXPECT_THAT(r.err, HasSubstr("warning: sequence seq: 3 depth frames but 4 label frames; using "
                               "the first 3"));
  EXPECT_THAT(ReadText(Out() / "report.md"), HasSubstr("frame number(s) missing"));
}

TEST_F(CliTest, NanInLabels) {
  MakeDataset(3);
  SetLabelLine(9, "1, nan, 300");  // frame 1 (lines 8-13), its second point
  ExpectReportedError(Eval(),
                      {LabelFile().string() +
                       ": line 9 (frame 1): value \"nan\" is not finite in \"1, nan, 300\""});
}

TEST_F(CliTest, InfInLabels) {
  MakeDataset(3);
  SetLabelLine(1, "-inf, 2, 300");
  ExpectReportedError(Eval(), {LabelFile().string() + ": line 1 (frame 0): value \"-inf\" is not "
                                                      "finite"});
}

TEST_F(CliTest, GarbageInLabels) {
  MakeDataset(3);
  SetLabelLine(16, "12.5, 4.0, abc");  // frame 2
  ExpectReportedError(
      Eval(), {LabelFile().string() + ": line 16 (frame 2): cannot parse \"abc\" as a number"});
  SetLabelLine(16, "12.5, 4.0");
  ExpectReportedError(
      Eval(), {LabelFile().string() + ": line 16 (frame 2): expected 3 comma-separated values"});
}

TEST_F(CliTest, LabelFileWithPartialLastFrame) {
  MakeDataset(3);
  std::string text = ReadText(LabelFile());
  text += "1, 2, 300\n1, 2, 300\n";
  WriteFile(LabelFile(), text);
  ExpectReportedError(
      Eval(), {LabelFile().string() + ": last frame 3 is partial: 2 of 6 points at end of file"});
}

TEST_F(CliTest, EmptySequenceFolder) {
  MakeDataset(2);
  for (int i = 0; i < 2; ++i) fs::remove(DepthFile(i));
  ExpectReportedError(Eval(), {"sequence seq: no depth PNGs in " + DepthDir().string()});
}

TEST_F(CliTest, DatasetWithoutSequences) {
  fs::create_directories(data_ / "not_a_sequence");
  ExpectReportedError(Eval(), {data_.string() + ": no sequence folders (<seq>/tof/depth) found"});
}

TEST_F(CliTest, NonExistentDataPath) {
  const fs::path missing = dir_ / "no_such_dataset";
  ExpectUsageError(Run({"eval", "--data", missing.string(), "--out", Out().string()}),
                   {"--data: Directory does not exist: " + missing.string()});
}

TEST_F(CliTest, NonExistentSequence) {
  MakeDataset(2);
  ExpectReportedError(Eval({"--sequences", "nope"}),
                      {"sequence nope: folder " + (data_ / "nope").string() + " does not exist"});
}

TEST_F(CliTest, BadCameraJson) {
  MakeDataset(2);
  WriteFile(data_ / "camera.json", R"({"fx": 30, "fy": 30, "cx": 16, "cy": 12, "width": 32})");
  ExpectReportedError(Eval(), {(data_ / "camera.json").string() + ": missing key \"height\""});
}

// Tests may run as root, where a read-only folder is still writable: the output folder's
// parent is a regular file instead, which nobody can create a folder in.
TEST_F(CliTest, UnwritableOutputFolder) {
  MakeDataset(2);
  const fs::path file = WriteFile(dir_ / "file.txt", "a file, not a folder");
  const fs::path out = file / "out";
  const RunResult r = Run({"eval", "--data", data_.string(), "--out", out.string()});
  ExpectReportedError(r, {out.string() + ": cannot create the output folder: Not a directory"});
  // Before the run, not after it.
  EXPECT_THAT(r.err, Not(HasSubstr("[tracker]")));
  ExpectReportedError(Run({"eval", "--data", data_.string(), "--out", "/proc/version/out"}),
                      {"/proc/version/out: cannot create the output folder"});
  ExpectReportedError(
      Run({"sweep", "--data", data_.string(), "--out", out.string(), "--param", "alpha=0.5"}),
      {out.string() + ": cannot create the output folder"});
}

TEST_F(CliTest, ConfigWithUnknownKey) {
  MakeDataset(2);
  const fs::path config = WriteFile(dir_ / "bad.json", R"({"weights": {"colx": 1.0}})");
  ExpectReportedError(Eval({"--config", config.string()}),
                      {config.string() + ": unknown config key 'weights.colx'"});
}

TEST_F(CliTest, ConfigWithValueOutOfRange) {
  MakeDataset(2);
  const fs::path config = WriteFile(dir_ / "range.json", R"({"alpha": 3})");
  ExpectReportedError(Eval({"--config", config.string()}),
                      {config.string() + ": config key alpha = 3: must be in [0, 1]"});
  WriteFile(config, R"({"iterations": 4294967306})");
  ExpectReportedError(Eval({"--config", config.string()}),
                      {config.string() + ": config key iterations = 4294967306: out of range"});
}

TEST_F(CliTest, ConfigNotJsonOrMissing) {
  MakeDataset(2);
  const fs::path config = WriteFile(dir_ / "broken.json", "{ not json");
  ExpectReportedError(Eval({"--config", config.string()}), {config.string() + ": not valid JSON"});
  const fs::path missing = dir_ / "missing.json";
  ExpectUsageError(Eval({"--config", missing.string()}),
                   {"--config: File does not exist: " + missing.string()});
}

TEST_F(CliTest, BadLabelAxes) {
  MakeDataset(2);
  ExpectUsageError(Eval({"--label-axes", "sideways"}),
                   {"--label-axes", "must be one of as-is, neg-x, neg-y, neg-xy"});
}

// ---------------------------------------------------------------------------------------
// handtrack score: predictions of another program

// The per-frame error columns (sequence, frame, error_mm, thumb_mm .. little_mm) of one
// method's rows of a per_frame.csv.
std::vector<std::string> ErrorColumns(const std::string& csv, const std::string& method) {
  std::vector<std::string> rows;
  std::stringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field, row;
    std::getline(fields, field, ',');
    if (field != method) continue;
    for (int i = 0; i < 8 && std::getline(fields, field, ','); ++i) row += field + ",";
    rows.push_back(row);
  }
  return rows;
}

TEST_F(CliTest, EvalThenScoreGiveTheSameNumbers) {
  MakeDataset(4);
  const RunResult e = Eval({"--write-predictions"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto evaluated = nlohmann::json::parse(ReadText(Out() / "summary.json"));
  ASSERT_GE(evaluated["methods"].size(), 2u);  // the tracker and the baseline
  for (const auto& [method, figures] : evaluated["methods"].items()) {
    SCOPED_TRACE(method);
    const fs::path pred = Out() / "predictions" / method;
    EXPECT_TRUE(fs::exists(pred / "seq.txt"));
    const fs::path out = dir_ / ("score_" + method);
    const RunResult r =
        Run({"score", "--data", data_.string(), "--pred", pred.string(), "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto scored = nlohmann::json::parse(ReadText(out / "summary.json"));
    EXPECT_EQ(scored["method"], method);
    EXPECT_EQ(scored["dataset_hash"], evaluated["dataset_hash"]);
    for (const auto& [seq, s] : figures["sequences"].items()) {
      const auto& c = scored["sequences"][seq];
      for (const char* key : {"frames", "valid_frames", "mean_error_mm", "pct_below_mm"})
        EXPECT_EQ(c[key], s[key]) << seq << " " << key;
    }
    EXPECT_EQ(scored["overall"]["mean_error_mm"], figures["overall"]["mean_error_mm"]);
    EXPECT_EQ(ErrorColumns(ReadText(out / "per_frame.csv"), method),
              ErrorColumns(ReadText(Out() / "per_frame.csv"), method));
    EXPECT_THAT(ReadText(out / "report.md"), HasSubstr("fingertips = joints 1, 2, 3, 4, 5"));
  }
}

class ScoreCliTest : public CliTest {
 protected:
  // Labels only (no depth) of 3 frames, and predictions equal to them.
  void SetUp() override {
    CliTest::SetUp();
    MakeDataset(3);
    fs::remove_all(data_ / "seq" / "tof");
    std::string lines;
    for (int f = 0; f < 3; ++f)
      lines += "-20 -30 300 -12 -30 300 -4 -30 300 4 -30 300 12 -30 300\n";
    WritePred(lines);
  }
  void WritePred(const std::string& text) { WriteFile(PredFile(), text); }
  fs::path PredFile() const { return dir_ / "pred" / "seq.txt"; }
  RunResult Score(std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {
        "score", "--data",      data_.string(), "--pred", (dir_ / "pred").string(),
        "--out", Out().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return Run(args);
  }
};

TEST_F(ScoreCliTest, LabelsWithoutDepthAreScored) {
  const RunResult r = Score({"--name", "mine"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("mine: mean fingertip error 0.00 mm"));
  const std::string report = ReadText(Out() / "report.md");
  EXPECT_THAT(report, HasSubstr("as-is (default; no depth to check)"));
  EXPECT_THAT(report, HasSubstr("prediction axes relative to the labels: **as-is**"));
  EXPECT_THAT(report, HasSubstr("## Published results on the real Dexter 1"));
  const RunResult x = Score({"--pred-axes", "neg-x", "--label-axes", "neg-y"});
  ASSERT_EQ(x.exit_code, 0) << x.err;
  EXPECT_THAT(ReadText(Out() / "report.md"), HasSubstr("neg-y (--label-axes; no depth to check)"));
}

TEST_F(ScoreCliTest, FewerLinesWarnAndAreLeftOut) {
  WritePred("-20 -30 300 -12 -30 300 -4 -30 300 4 -30 300 12 -30 300\n");
  const RunResult r = Score();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: sequence seq: " + PredFile().string() +
                               " has 1 prediction lines for 3 label frames; frames 1-2 left "
                               "unscored"));
  const auto summary = nlohmann::json::parse(ReadText(Out() / "summary.json"));
  EXPECT_EQ(summary["sequences"]["seq"]["frames"], 1);
  EXPECT_EQ(summary["labels"]["seq"]["frames"], 3);
  EXPECT_THAT(ReadText(Out() / "report.md"), HasSubstr("frames 1-2 left unscored"));
}

TEST_F(ScoreCliTest, BadPredictionsNameTheFileAndLine) {
  const std::string line = "-20 -30 300 -12 -30 300 -4 -30 300 4 -30 300 12 -30 300\n";
  WritePred(line + line + line + line);
  ExpectReportedError(Score(), {PredFile().string() + ": line 4: 4 prediction lines, but "
                                                      "sequence seq has 3 label frames"});
  WritePred(line + "1 2 3 4\n");
  ExpectReportedError(Score(), {PredFile().string() + ": line 2 (frame 1): 4 numbers, not a "
                                                      "multiple of 3"});
  WritePred(line + "1 2 3 4 5 6 7 8 9 10 11 12\n");
  ExpectReportedError(Score(), {PredFile().string() + ": line 2 (frame 1): 4 joints, but joint 5 "
                                                      "is asked for"});
  WritePred(line + line);
  ExpectReportedError(Score({"--tips", "1,2,3,4,8"}),
                      {PredFile().string() + ": line 1 (frame 0): 5 joints, but joint 8"});
  WritePred(line + "1 2 inf 4 5 6 7 8 9 10 11 12 13 14 15\n");
  ExpectReportedError(Score(), {PredFile().string() + ": line 2 (frame 1): value \"inf\" (joint "
                                                      "1) is not finite"});
  fs::remove(PredFile());
  ExpectReportedError(Score(), {"sequence seq: no predictions: none of " + PredFile().string()});
}

TEST_F(ScoreCliTest, BadOptions) {
  ExpectUsageError(Score({"--tips", "1,2,3"}), {"--tips", "expected five joint numbers"});
  ExpectUsageError(Score({"--pred-axes", "up"}), {"--pred-axes", "must be one of as-is"});
  ExpectUsageError(Score({"--pred-axes", ""}), {"--pred-axes", "must be one of as-is"});
}

}  // namespace
}  // namespace handtrack
