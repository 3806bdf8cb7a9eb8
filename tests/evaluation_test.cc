// The evaluation runner and the report writer on frames without a hand: all pixels
// invalid (0, or the sensor's no-measurement code), everything out of range, or NaN. The
// tracker must keep its last pose, mark the frame lost and carry on, and no NaN or inf may
// reach a pose, an error figure or a result file.
#include "eval/evaluation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "datasets/depth_png.h"
#include "datasets/dexter_reader.h"
#include "datasets/label_text.h"
#include "eval/baseline.h"
#include "eval/provenance.h"
#include "eval/report.h"
#include "eval/tracker_method.h"
#include "eval/user_model_report.h"
#include "test_files.h"
#include "test_scenes.h"

namespace handtrack::eval {
namespace {

namespace fs = std::filesystem;
using testing_files::ReadText;
using testing_scenes::OpenHandAt;
using testing_scenes::PaintModel;

// What each frame of a test sequence holds.
enum class Frame { kHand, kZero, kNoMeasurement, kFar, kNan };

bool HasHand(Frame f) { return f == Frame::kHand; }

// NaN cannot be stored in a 16-bit PNG: the sequence is written with an empty frame there
// and this method wrapper puts the NaN in before the method sees it.
class NanFramesRunner : public SequenceRunner {
 public:
  NanFramesRunner(std::unique_ptr<SequenceRunner> inner, std::set<size_t> nan_frames)
      : inner_(std::move(inner)), nan_frames_(std::move(nan_frames)) {}
  MethodFrame Step(const DepthImage& depth) override {
    if (!nan_frames_.count(frame_++)) return inner_->Step(depth);
    DepthImage nan = depth;
    std::fill(nan.depth_mm.begin(), nan.depth_mm.end(), std::numeric_limits<float>::quiet_NaN());
    return inner_->Step(nan);
  }
  nlohmann::json Info() const override { return inner_->Info(); }

 private:
  std::unique_ptr<SequenceRunner> inner_;
  std::set<size_t> nan_frames_;
  size_t frame_ = 0;
};

Method WithNanFrames(Method inner, std::map<std::string, std::set<size_t>> nan_frames) {
  Method m = inner;
  m.start = [inner, nan_frames](const SequenceInput& input) {
    const auto it = nan_frames.find(input.name);
    return std::make_unique<NanFramesRunner>(
        inner.start(input), it == nan_frames.end() ? std::set<size_t>{} : it->second);
  };
  return m;
}

// Every number in `j` is finite and nothing is null (nlohmann writes NaN and inf as null).
void ExpectAllFinite(const nlohmann::json& j, const std::string& where) {
  if (j.is_null()) ADD_FAILURE() << where << " is null";
  if (j.is_number_float()) {
    EXPECT_TRUE(std::isfinite(j.get<double>())) << where;
  }
  if (j.is_structured()) {
    for (const auto& [key, value] : j.items()) ExpectAllFinite(value, where + "/" + key);
  }
}

class BadFramesTest : public testing::Test {
 protected:
  // A sequence in the Dexter layout (Senz3D camera): the default hand model moving
  // sideways where the frame has a hand, labels on its fingertips in every frame.
  void WriteSequence(const std::string& name, const std::vector<Frame>& frames) {
    const CameraIntrinsics camera = Senz3dIntrinsics();
    const HandModel model = MakeHandModel();
    const fs::path depth_dir = root_ / "data" / name / "tof" / "depth";
    fs::create_directories(depth_dir);
    fs::create_directories(root_ / "data" / name / "annotations");
    std::vector<datasets::LabelFrame> labels;
    for (size_t f = 0; f < frames.size(); ++f) {
      const HandPose theta = OpenHandAt(-10 + 2.0 * f, 70, 340);
      const auto tips = ModelFingertips(model, ForwardKinematics(model.shape, theta));
      datasets::LabelFrame label;
      for (int i = 0; i < kNumFingers; ++i) label.point_mm[i] = tips[i], label.valid[i] = true;
      labels.push_back(label);

      std::vector<uint16_t> raw(camera.width * camera.height, 0);
      if (frames[f] == Frame::kHand) {
        const DepthImage depth = PaintModel(model, theta, camera);
        for (size_t p = 0; p < raw.size(); ++p)
          raw[p] = static_cast<uint16_t>(std::lround(depth.depth_mm[p]));
      } else if (frames[f] == Frame::kNoMeasurement) {
        std::fill(raw.begin(), raw.end(), 65535);
      } else if (frames[f] == Frame::kFar) {
        std::fill(raw.begin(), raw.end(), 2000);  // beyond the 600 mm range cut
      }
      datasets::WriteDepthPng(depth_dir / ("depth_" + std::to_string(f) + ".png"), camera.width,
                              camera.height, raw);
    }
    datasets::WritePos3D(root_ / "data" / name / "annotations" / "Pos3D.txt", labels);
    frames_[name] = frames;
  }

  std::map<std::string, std::set<size_t>> NanFrames() const {
    std::map<std::string, std::set<size_t>> nan;
    for (const auto& [name, frames] : frames_) {
      for (size_t f = 0; f < frames.size(); ++f)
        if (frames[f] == Frame::kNan) nan[name].insert(f);
    }
    return nan;
  }

  const testing_files::TempFolder folder_{"evaluation_test"};
  const fs::path root_ = folder_.path();
  std::map<std::string, std::vector<Frame>> frames_;
};

TEST_F(BadFramesTest, LostFramesHoldThePoseAndNothingNonFiniteReachesTheReport) {
  using F = Frame;
  WriteSequence("lost_middle", {F::kHand, F::kHand, F::kHand, F::kZero, F::kFar, F::kHand, F::kHand,
                                F::kNoMeasurement, F::kHand, F::kNan, F::kHand});
  WriteSequence("lost_first", {F::kNan, F::kZero, F::kHand, F::kHand, F::kHand, F::kFar});

  EvalOptions options;
  options.data_dir = root_ / "data";
  options.source_dir = HT_SOURCE_DIR;
  options.progress = false;
  // Told the side, as tracker_test.cc's painted right hands are: on paintings of its own
  // model hands.side = auto can take the left after a few frames (tracker.cc, LeftWins), as
  // it did here in the sanitizer build, and then every frame is far off.
  TrackerConfig config;
  config.hands.side = "right";
  const std::vector<Method> methods = {
      WithNanFrames(TrackerMethod(config), NanFrames()),
      WithNanFrames(RestPoseBaseline(config.preprocess.near_mm, config.preprocess.far_mm),
                    NanFrames())};
  const EvalRun run = RunEvaluation(options, methods);

  ASSERT_EQ(run.methods.size(), 2u);
  for (const MethodRun& m : run.methods) {
    ASSERT_EQ(m.sequences.size(), 2u);
    EXPECT_TRUE(std::isfinite(m.overall.mean_error_mm)) << m.name;
    EXPECT_TRUE(std::isfinite(m.overall.mean_error_mm_all_frames)) << m.name;
    for (const SequenceRun& s : m.sequences) {
      EXPECT_TRUE(std::isfinite(s.score.mean_error_mm)) << m.name << " " << s.name;
      for (size_t f = 0; f < s.frames.size(); ++f) {
        SCOPED_TRACE(m.name + " " + s.name + " frame " + std::to_string(f));
        for (const Eigen::Vector3d& tip : s.frames[f].tips_in_camera) EXPECT_TRUE(tip.allFinite());
        ASSERT_TRUE(s.errors_mm[f].has_value());
        EXPECT_TRUE(std::isfinite(*s.errors_mm[f]));
        EXPECT_TRUE(std::isfinite(s.frames[f].frame_ms()));
      }
    }
  }

  // The tracker: lost where there is no hand, the last pose held, tracking resumed.
  const MethodRun& tracker = run.methods[0];
  for (const SequenceRun& s : tracker.sequences) {
    const std::vector<Frame>& kinds = frames_.at(s.name);
    ASSERT_EQ(s.frames.size(), kinds.size());
    for (size_t f = 0; f < kinds.size(); ++f) {
      SCOPED_TRACE(s.name + " frame " + std::to_string(f));
      EXPECT_EQ(s.frames[f].lost, !HasHand(kinds[f]));
      const bool tracked_before =
          std::any_of(kinds.begin(), kinds.begin() + f, [](Frame k) { return HasHand(k); });
      if (!HasHand(kinds[f]) && tracked_before) {
        for (int i = 0; i < 5; ++i)
          EXPECT_EQ(s.frames[f].tips_in_camera[i], s.frames[f - 1].tips_in_camera[i]);
      }
      if (HasHand(kinds[f])) {
        EXPECT_LT(*s.errors_mm[f], 25.0);  // carried on tracking
      }
    }
  }

  const fs::path out = root_ / "out";
  WriteEvalOutputs(run, out);
  ExpectAllFinite(nlohmann::json::parse(ReadText(out / "summary.json")), "summary.json");
  const std::regex non_finite("(^|[^a-z])(nan|inf|infinity)([^a-z]|$)", std::regex::icase);
  for (const char* file : {"per_frame.csv", "report.md"}) {
    std::stringstream text(ReadText(out / file));
    std::string line;
    for (int n = 1; std::getline(text, line); ++n) {
      EXPECT_FALSE(std::regex_search(line, non_finite)) << file << " line " << n << ": " << line;
    }
  }
  // The lost frames are marked in per_frame.csv (column "lost", the 12th); the others give
  // the tracker's iterations (the 16th: 60 on the first frame, at least 10 after), and a
  // frame that tried recovery (the 14th) names the triggers that fired (alarms, the 17th);
  // a frame far off names its failure kind (the 18th).
  std::stringstream csv(ReadText(out / "per_frame.csv"));
  std::string row;
  int lost_rows = 0, rows_with_iterations = 0;
  while (std::getline(csv, row)) {
    if (row.rfind("tracker,", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream cell_stream(row);
    for (std::string cell; std::getline(cell_stream, cell, ',');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 12u) << row;  // getline drops a trailing empty cell
    lost_rows += cells[11] == "1";
    if (cells[11] == "0") {
      ASSERT_GE(cells.size(), 16u) << row;
      ASSERT_LE(cells.size(), 18u) << row;
      EXPECT_GE(std::stoi(cells[15]), 10) << row;
      ++rows_with_iterations;
      if (cells[13] == "1") {
        EXPECT_TRUE(cells.size() >= 17 && !cells[16].empty()) << row;
      }
    }
  }
  EXPECT_EQ(lost_rows, 4 + 3);
  EXPECT_GT(rows_with_iterations, 0);
}

// The results do not depend on the threads: at 1, 2 and 3 threads (3 threads on 2
// sequences split the methods into groups, each decoding the frames itself).
TEST_F(BadFramesTest, ResultsDoNotDependOnTheThreads) {
  using F = Frame;
  WriteSequence("a", {F::kHand, F::kHand, F::kZero, F::kHand, F::kHand, F::kHand});
  WriteSequence("b", {F::kHand, F::kHand, F::kHand, F::kFar, F::kHand});
  TrackerConfig no_recovery;
  no_recovery.recovery.enabled = false;
  const std::vector<Method> methods = {TrackerMethod(TrackerConfig{}),
                                       TrackerMethod(no_recovery, "no_recovery"),
                                       RestPoseBaseline()};
  EvalOptions options;
  options.data_dir = root_ / "data";
  options.source_dir = HT_SOURCE_DIR;
  options.progress = false;
  std::vector<EvalRun> runs;
  for (const int threads : {1, 2, 3}) {
    options.threads = threads;
    runs.push_back(RunEvaluation(options, methods));
  }
  EXPECT_EQ(runs[0].threads, 1);
  EXPECT_EQ(runs[2].threads, 3);
  for (size_t r = 1; r < runs.size(); ++r) {
    ASSERT_EQ(runs[r].methods.size(), methods.size());
    EXPECT_EQ(runs[r].dataset_hash, runs[0].dataset_hash);
    for (size_t k = 0; k < methods.size(); ++k) {
      const MethodRun &m = runs[r].methods[k], &m0 = runs[0].methods[k];
      EXPECT_EQ(m.name, methods[k].name);
      EXPECT_EQ(m.overall.mean_error_mm, m0.overall.mean_error_mm) << m.name;
      ASSERT_EQ(m.sequences.size(), 2u);
      for (size_t s = 0; s < 2; ++s) {
        EXPECT_EQ(m.sequences[s].name, m0.sequences[s].name);
        EXPECT_EQ(m.sequences[s].errors_mm, m0.sequences[s].errors_mm) << m.name << " " << s;
        nlohmann::json info = m.sequences[s].info, info0 = m0.sequences[s].info;
        info.erase("user_fit_ms"), info0.erase("user_fit_ms");  // a time
        EXPECT_EQ(info.dump(), info0.dump()) << m.name << " " << s;
      }
    }
  }
}

// The report splits the frame time into the frames with a recovery attempt and the others.
TEST(Report, FrameTimeOfRecoveryAttemptsApart) {
  const testing_files::TempFolder folder("report_test");
  EvalRun run;
  MethodRun m;
  m.name = "tracker";
  SequenceRun s;
  s.name = "seq";
  for (const auto& [ms, tried] :
       {std::pair{1.0, false}, {1.0, false}, {10.0, true}, {2.0, false}}) {
    MethodFrame f;
    f.tips_in_camera.fill(Eigen::Vector3d::Zero());
    f.optimize_ms = ms, f.recovery_tried = tried;
    s.frames.push_back(f);
    s.errors_mm.push_back(5.0);
    s.tip_errors_mm.push_back({5.0, 5.0, 5.0, 5.0, 5.0});
  }
  m.sequences.push_back(s);
  m.overall.frame_ms_median = 1.5;
  run.methods.push_back(m);
  WriteEvalOutputs(run, folder.path());
  EXPECT_THAT(ReadText(folder.path() / "report.md"),
              testing::HasSubstr("Frames with a recovery attempt: 1 of 4 (25%), median 10.00 ms; "
                                 "the others: median 1.00 ms"));
  const nlohmann::json overall = nlohmann::json::parse(
      ReadText(folder.path() / "summary.json"))["methods"]["tracker"]["overall"];
  EXPECT_EQ(overall["frame_ms_recovery_tried"]["frames"], 1);
  EXPECT_EQ(overall["frame_ms_no_recovery_attempt"]["frames"], 3);
}

// The dataset hash that results carry: the same data hashes the same wherever it is, side
// files do not count, and any changed byte of the data (also in a last partial word) does.
TEST(Provenance, DatasetHashFollowsTheDataOnly) {
  using testing_files::TempFolder;
  auto fill = [](const TempFolder& dir, const std::string& depth_bytes) {
    dir.Write("camera.json", "{\"width\": 4}");
    dir.Write("seq/tof/depth/000000.png", depth_bytes);
    dir.Write("contact_sheet.png", "a picture");
  };
  const std::string data = "0123456789abcdefXYZ";  // 19 bytes: two words and 3 more
  TempFolder a("hash_a"), b("hash_b");
  fill(a, data);
  fill(b, data);
  const std::string hash = DatasetHash(a.path());
  EXPECT_THAT(hash, testing::StartsWith("fnv1a64w:"));
  EXPECT_EQ(DatasetHash(b.path()), hash);
  b.Write("contact_sheet.png", "another picture");
  EXPECT_EQ(DatasetHash(b.path()), hash);
  for (const size_t i : {size_t{0}, size_t{9}, data.size() - 1}) {
    std::string changed = data;
    changed[i] ^= 1;
    b.Write("seq/tof/depth/000000.png", changed);
    EXPECT_NE(DatasetHash(b.path()), hash) << "byte " << i;
  }
}

// A synthetic dataset's subjects against the fitted models: a single-hand sequence's and
// a two-hand sequence's hand, in % of the subject's; a sequence without a subject and a
// method without a user model are left out.
TEST(UserModelReport, FittedModelAgainstTheSubject) {
  EvalRun run;
  run.dataset_info = nlohmann::json::parse(R"({
    "subjects": {"2": {"hand_length_mm": 160, "palm_length_mm": 85, "palm_width_mm": 75,
                       "finger_thickness_mm": 16}},
    "sequences": {"a": {"subject": 2}, "b": {"hands": {"right": {"subject": 2}}}, "c": {}}})");
  run.dataset_info["subjects"]["2"]["palm_length_mm"] = "not a number";  // that cell: "–"
  auto model = [](double length) {
    return nlohmann::json{{"hand_length_mm", length},
                          {"palm_length_mm", 85},
                          {"palm_width_mm", 75},
                          {"finger_thickness_mm", 20}};
  };
  MethodRun tracker;
  tracker.name = "tracker";
  tracker.sequences.resize(3);
  tracker.sequences[0].name = "a";
  tracker.sequences[0].info = {{"user_model", model(176)}};
  tracker.sequences[1].name = "b";
  tracker.sequences[1].info = {{"hands", {{"right", {{"user_model", model(144)}}}}}};
  tracker.sequences[2].name = "c";
  tracker.sequences[2].info = {{"user_model", model(100)}};
  MethodRun other;
  other.name = "other";
  other.sequences.resize(1);
  other.sequences[0].name = "a";
  run.methods = {tracker, other};
  const nlohmann::json e = UserModelErrorJson(run, run.methods[0]);
  EXPECT_EQ(e["hand_length_mm"]["hands"], 2);
  EXPECT_NEAR(e["hand_length_mm"]["mean_abs_error_pct"].get<double>(), 10, 1e-9);
  EXPECT_NEAR(e["hand_length_mm"]["mean_error_pct"].get<double>(), 0, 1e-9);
  EXPECT_NEAR(e["finger_thickness_mm"]["mean_error_pct"].get<double>(), 25, 1e-9);
  EXPECT_TRUE(UserModelErrorJson(run, run.methods[1]).is_null());
  const std::string md = UserModelMarkdown(run);
  EXPECT_THAT(md, testing::HasSubstr("| tracker | a | – | 2 | 160 / 176 (+10.0%) | – |"));
  EXPECT_FALSE(e.contains("palm_length_mm"));
  EXPECT_THAT(md, testing::HasSubstr("| tracker | b | right | 2 | 160 / 144 (-10.0%) |"));
  EXPECT_THAT(md, testing::Not(testing::HasSubstr("| c |")));
  EXPECT_THAT(md, testing::Not(testing::HasSubstr("| other |")));
  run.dataset_info = nlohmann::json::object();
  EXPECT_EQ(UserModelMarkdown(run), "");
  // Without subjects, each fitted model in mm.
  const std::string fitted = FittedModelsMarkdown(run.methods[0]);
  EXPECT_THAT(fitted, testing::HasSubstr("| a | – | 176 | 85 | 75 | 20 |"));
  EXPECT_THAT(fitted, testing::HasSubstr("| b | right | 144 | 85 | 75 | 20 |"));
  EXPECT_EQ(FittedModelsMarkdown(run.methods[1]), "");
}

}  // namespace
}  // namespace handtrack::eval
