// Hands with sides in the evaluation: a hand-written two-hand sequence (and a left-hand
// one) scored for methods whose fingertips are the labels moved by known offsets, so that
// every figure is known: each hand against the labels of its side, the overlap frames
// apart from the others, a single-hand method's other hand unscored, the side warning,
// the result files, and the saved result read back.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "datasets/camera_file.h"
#include "datasets/label_text.h"
#include "eval/alarms_report.h"
#include "eval/evaluation.h"
#include "eval/hand_report.h"
#include "eval/hand_scores.h"
#include "eval/report.h"
#include "eval/score.h"
#include "eval/sequence_result.h"
#include "eval/tracker_method.h"
#include "eval/write_predictions.h"
#include "test_files.h"

namespace handtrack::eval {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;
using testing::Not;
using testing_files::ReadText;
using testing_files::TempFolder;

constexpr int kFrames = 4;
const std::vector<int> kOverlapPx = {0, 0, 30, 40};  // frames 2 and 3 overlap

// Every label point of a hand at one place: the right hand at x = -50, the left at +50.
Eigen::Vector3d HandAt(HandSide side) { return {side == HandSide::kLeft ? 50.0 : -50.0, 0, 400}; }

datasets::LabelFrame Labels(HandSide side) {
  datasets::LabelFrame f;
  for (int k = 0; k < datasets::kNumLabelPoints; ++k)
    f.point_mm[k] = HandAt(side), f.valid[k] = true;
  return f;
}

Fingertips TipsAt(const Eigen::Vector3d& p) {
  Fingertips tips;
  tips.fill(p);
  return tips;
}

// A dataset of two sequences: "both" labels two hands (with hands_overlap.txt), "lefty"
// a left hand alone (at the left hand's place).
void WriteDataset(const fs::path& root) {
  const CameraIntrinsics camera = testing_files::TinyCamera();
  datasets::WriteCameraJson(root / "camera.json", camera);
  DepthImage depth;
  depth.width = camera.width, depth.height = camera.height;
  depth.depth_mm.assign(camera.width * camera.height, 400.0f);
  for (const std::string seq : {"both", "lefty"}) {
    fs::create_directories(root / seq / "tof" / "depth");
    for (int f = 0; f < kFrames; ++f)
      testing_files::WriteDepthFrame(
          root / seq / "tof" / "depth" / ("depth_" + std::to_string(f) + ".png"), depth);
  }
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    const fs::path dir = root / "both" / "annotations" / std::string(HandSideName(side));
    fs::create_directories(dir);
    datasets::WritePos3D(dir / "Pos3D.txt", std::vector(kFrames, Labels(side)));
  }
  std::string overlap;
  for (int px : kOverlapPx) overlap += std::to_string(px) + "\n";
  std::ofstream(root / "both" / "annotations" / "hands_overlap.txt") << overlap;
  fs::create_directories(root / "lefty" / "annotations" / "left");
  datasets::WritePos3D(root / "lefty" / "annotations" / "left" / "Pos3D.txt",
                       std::vector(kFrames, Labels(HandSide::kLeft)));
}

// Each frame: the hand of `side` (when set; else a hand without a side) where that side's
// labels are, moved own_mm in x, and with `second`, the other side's hand moved
// second_mm (second_overlap_mm on the overlap frames). It knows the places, not the labels.
class FakeRunner : public SequenceRunner {
 public:
  FakeRunner(std::optional<HandSide> side, bool second, double own_mm, double second_mm,
             double second_overlap_mm)
      : side_(side),
        second_(second),
        own_mm_(own_mm),
        second_mm_(second_mm),
        second_overlap_mm_(second_overlap_mm) {}
  MethodFrame Step(const DepthImage&) override {
    const HandSide own = side_.value_or(HandSide::kRight);
    MethodFrame m;
    m.tips_in_camera = TipsAt(HandAt(own) + Eigen::Vector3d(own_mm_, 0, 0));
    m.side = side_;
    m.optimize_ms = 1;
    if (second_) {
      const double dx = kOverlapPx[frame_] > 0 ? second_overlap_mm_ : second_mm_;
      m.second_hand = SecondHand{TipsAt(HandAt(OtherSide(own)) + Eigen::Vector3d(dx, 0, 0)),
                                 std::nullopt, false, std::nullopt};
    }
    ++frame_;
    return m;
  }

 private:
  std::optional<HandSide> side_;
  bool second_;
  double own_mm_, second_mm_, second_overlap_mm_;
  size_t frame_ = 0;
};

Method Fake(const std::string& name, std::optional<HandSide> side, bool second, double own_mm,
            double second_mm = 0, double second_overlap_mm = 0) {
  Method m;
  m.name = name;
  m.config = {{"fake", name}};
  m.start = [=](const SequenceInput&) {
    return std::make_unique<FakeRunner>(side, second, own_mm, second_mm, second_overlap_mm);
  };
  return m;
}

class TwoHandEvalTest : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteDataset(data_.path());
    options_.data_dir = data_.path();
    options_.read.label_axes = datasets::LabelAxes::kAsIs;  // no axis check on flat depth
    options_.progress = false;
    options_.threads = 1;
    // "tracker": two hands, right 10 mm off, left 20 mm off apart and 40 mm on overlap.
    // "swapper": two hands, each 10 mm from the other's place (100 mm apart).
    methods_ = {Fake("tracker", HandSide::kRight, true, 10, 20, 40),
                Fake("left_only", HandSide::kLeft, false, 5),
                Fake("no_side", std::nullopt, false, 3),
                Fake("swapper", HandSide::kRight, true, 90, -90, -90)};
    run_ = RunEvaluation(options_, methods_);
  }
  const SequenceRun& Run(size_t method, const std::string& seq) const {
    for (const SequenceRun& s : run_.methods[method].sequences)
      if (s.name == seq) return s;
    ADD_FAILURE() << "no sequence " << seq;
    return run_.methods[method].sequences[0];
  }

  TempFolder data_{"two_hand_eval"};
  EvalOptions options_;
  std::vector<Method> methods_;
  EvalRun run_;
};

TEST_F(TwoHandEvalTest, SequenceInfoHasTheSidesAndTheOverlap) {
  ASSERT_EQ(run_.sequences.size(), 2u);
  EXPECT_TRUE(run_.sequences[0].two_hands());
  EXPECT_EQ(run_.sequences[0].hands_overlap_px, kOverlapPx);
  EXPECT_EQ(run_.sequences[1].labelled_sides, std::vector<HandSide>{HandSide::kLeft});
}

TEST_F(TwoHandEvalTest, EachHandIsScoredAgainstTheLabelsOfItsSide) {
  const SequenceRun& two = Run(0, "both");
  ASSERT_EQ(two.hands.size(), 2u);
  EXPECT_EQ(two.hands[0].side, HandSide::kRight);
  EXPECT_EQ(two.hands[0].reported_frames, kFrames);
  EXPECT_NEAR(two.hands[0].score.mean_error_mm, 10, 1e-9);
  EXPECT_EQ(two.hands[1].side, HandSide::kLeft);
  EXPECT_NEAR(two.hands[1].score.mean_error_mm, 30, 1e-9);  // (20 + 20 + 40 + 40) / 4
  EXPECT_DOUBLE_EQ(two.hands[1].score.pct_below[3], 50);    // < 30 mm: the two at 20
  // The frame's own error: the right hand's.
  EXPECT_NEAR(two.score.mean_error_mm, 10, 1e-9);
}

TEST_F(TwoHandEvalTest, OverlapFramesAreScoredApart) {
  const HandRun& left = Run(0, "both").hands[1];
  EXPECT_EQ(left.overlap.valid_frames, 2);
  EXPECT_NEAR(left.overlap.mean_error_mm, 40, 1e-9);
  EXPECT_EQ(left.apart.valid_frames, 2);
  EXPECT_NEAR(left.apart.mean_error_mm, 20, 1e-9);
  const std::vector<HandOverall> overall = HandOveralls(run_.methods[0]);
  ASSERT_EQ(overall.size(), 2u);
  ASSERT_TRUE(overall[1].overlap_ratio());
  EXPECT_NEAR(*overall[1].overlap_ratio(), 2.0, 1e-9);
  EXPECT_NEAR(*overall[0].overlap_ratio(), 1.0, 1e-9);
}

// The command line's figure of a two-hand method is its right hand's (each frame's own),
// so the line gives each hand too: here the left is 30 mm off where the right is 10.
TEST_F(TwoHandEvalTest, TheCommandLineGivesEachHand) {
  const std::vector<HandOverall> overall = HandOveralls(run_.methods[0]);
  ASSERT_EQ(overall.size(), 2u);
  const std::string line = MethodSummaryLine(run_.methods[0]);
  EXPECT_THAT(line, HasSubstr(fmt::format("right {:.2f} mm, left {:.2f} mm",
                                          overall[0].mean_error_mm, overall[1].mean_error_mm)))
      << line;
  EXPECT_GT(overall[1].mean_error_mm, overall[0].mean_error_mm + 5);
  MethodRun one_hand = run_.methods[0];
  one_hand.sequences.erase(one_hand.sequences.begin());  // "lefty" only: no two-hand sequence
  EXPECT_THAT(MethodSummaryLine(one_hand), Not(HasSubstr("each hand"))) << line;
  // A single-hand method: its own hand is the line's figure.
  ASSERT_EQ(run_.methods[1].name, "left_only");
  EXPECT_THAT(MethodSummaryLine(run_.methods[1]), Not(HasSubstr("each hand")));
}

TEST_F(TwoHandEvalTest, SwappedHandsAreCounted) {
  const SequenceRun& swapper = Run(3, "both");
  ASSERT_EQ(swapper.hands[0].other_side_errors_mm.size(), size_t{kFrames});
  EXPECT_NEAR(*swapper.hands[0].other_side_errors_mm[0], 10, 1e-9);
  EXPECT_NEAR(*swapper.hands[0].errors_mm[0], 90, 1e-9);
  EXPECT_EQ(SwappedFrames(swapper), kFrames);
  // 10 and 20-40 mm off their own hands, 90-140 mm from the other's: not swapped.
  EXPECT_NEAR(*Run(0, "both").hands[1].other_side_errors_mm[0], 120, 1e-9);
  EXPECT_EQ(SwappedFrames(Run(0, "both")), 0);
  // One labelled hand: nothing to swap with.
  EXPECT_TRUE(Run(3, "lefty").hands.empty() ||
              Run(3, "lefty").hands[0].other_side_errors_mm.empty());
  EXPECT_EQ(SwappedFrames(Run(3, "lefty")), 0);
}

TEST_F(TwoHandEvalTest, ASingleHandMethodLeavesTheOtherHandUnscored) {
  const SequenceRun& left_only = Run(1, "both");
  EXPECT_EQ(left_only.hands[0].reported_frames, 0);
  EXPECT_EQ(left_only.hands[0].score.valid_frames, 0);
  EXPECT_NEAR(left_only.hands[1].score.mean_error_mm, 5, 1e-9);
  EXPECT_NEAR(left_only.score.mean_error_mm, 5, 1e-9);  // against the left labels
  // Without a side: a right hand, scored against the right labels (Sequence::labels).
  const SequenceRun& no_side = Run(2, "both");
  EXPECT_NEAR(no_side.hands[0].score.mean_error_mm, 3, 1e-9);
  EXPECT_EQ(no_side.hands[1].reported_frames, 0);
}

TEST_F(TwoHandEvalTest, ASideThatDiffersFromTheLabelsIsWarnedAbout) {
  // The two-hand fake's own hand is a right one: on the left-hand sequence it is scored
  // against the one labelled hand (the left, 100 mm away, less its 10 mm) and warned about.
  EXPECT_NEAR(Run(0, "lefty").score.mean_error_mm, 90, 1e-9);
  EXPECT_THAT(run_.warnings, testing::ElementsAre(
                                 "sequence lefty is labelled left; the tracker tracked it as right",
                                 "sequence lefty is labelled left; swapper tracked it as right"));
  EXPECT_NEAR(Run(1, "lefty").score.mean_error_mm, 5, 1e-9);
}

// eval --write-predictions, then score: each method's figures again, each hand's too. The
// two-hand methods write right/ and left/, "left_only" left/ (a sequence of two hands),
// "no_side" <sequence>.txt.
TEST_F(TwoHandEvalTest, WrittenPredictionsScoreEachHandTheSame) {
  TempFolder out("two_hand_eval_pred");
  WritePredictions(run_, out.path());
  const fs::path pred = out.path() / "predictions";
  EXPECT_TRUE(fs::exists(pred / "tracker" / "right" / "both.txt"));
  EXPECT_TRUE(fs::exists(pred / "tracker" / "left" / "lefty.txt"));
  EXPECT_TRUE(fs::exists(pred / "left_only" / "left" / "both.txt"));
  EXPECT_TRUE(fs::exists(pred / "left_only" / "lefty.txt"));  // one labelled hand: no folder
  EXPECT_TRUE(fs::exists(pred / "no_side" / "both.txt"));
  for (const MethodRun& evaluated : run_.methods) {
    SCOPED_TRACE(evaluated.name);
    ScoreOptions options;
    options.data_dir = data_.path();
    options.pred_dir = pred / evaluated.name;
    options.label_axes = datasets::LabelAxes::kAsIs;
    options.source_dir = HT_SOURCE_DIR;
    const EvalRun scored_run = ScorePredictions(options);
    EXPECT_EQ(scored_run.sequences[0].labelled_sides, run_.sequences[0].labelled_sides);
    EXPECT_EQ(scored_run.sequences[0].hands_overlap_px, kOverlapPx);
    const MethodRun& scored = scored_run.methods[0];
    ASSERT_EQ(scored.sequences.size(), evaluated.sequences.size());
    for (size_t k = 0; k < scored.sequences.size(); ++k) {
      const SequenceRun &e = evaluated.sequences[k], &c = scored.sequences[k];
      EXPECT_EQ(c.errors_mm, e.errors_mm) << e.name;
      ASSERT_EQ(c.hands.size(), e.hands.size()) << e.name;
      for (size_t h = 0; h < e.hands.size(); ++h) {
        EXPECT_EQ(c.hands[h].errors_mm, e.hands[h].errors_mm) << e.name << " hand " << h;
        EXPECT_EQ(c.hands[h].reported_frames, e.hands[h].reported_frames);
        EXPECT_DOUBLE_EQ(c.hands[h].overlap.mean_error_mm, e.hands[h].overlap.mean_error_mm);
        EXPECT_DOUBLE_EQ(c.hands[h].apart.mean_error_mm, e.hands[h].apart.mean_error_mm);
      }
    }
    EXPECT_DOUBLE_EQ(scored.overall.mean_error_mm, evaluated.overall.mean_error_mm);
  }
}

TEST_F(TwoHandEvalTest, ResultFilesReportEachHand) {
  TempFolder out("two_hand_eval_out");
  ASSERT_EQ(run_.methods[0].sequences[0].name, "both");
  run_.methods[0].sequences[0].info = {{"hands", {{"left", {{"recovery_tried_frames", 3}}}}},
                                       {"scale", 1.23456}};
  // Two frames of the tracker's raised alarms.
  run_.methods[0].sequences[0].frames[0].alarms = "iou_drop";
  run_.methods[0].sequences[0].frames[1].alarms = "min_iou+iou_drop";
  size_t frames = 0;
  for (const SequenceRun& s : run_.methods[0].sequences) frames += s.frames.size();
  WriteEvalOutputs(run_, out.path());
  const std::string md = ReadText(out.path() / "report.md");
  // The triggers: the tracker's row only (the other methods name none).
  const auto pct = [&](int n) {
    char text[16];
    std::snprintf(text, sizeof text, "%.1f%%", 100.0 * n / static_cast<double>(frames));
    return std::string(text);
  };
  EXPECT_THAT(md, HasSubstr("## Failure triggers"));
  EXPECT_THAT(md, HasSubstr("| tracker | " + std::to_string(frames) + " | " + pct(2) + " | " +
                            pct(1) + " | 0.0% | 0.0% | " + pct(2) + " |\n\n"));
  EXPECT_THAT(md, Not(HasSubstr("| swapper | " + std::to_string(frames) + " | ")));
  // handtrack track's form: a row per sequence, none for lefty (no alarms).
  const std::vector<MethodFrame>& both = run_.methods[0].sequences[0].frames;
  ASSERT_EQ(both.size(), 4u);
  const std::string by_sequence = SequenceAlarmsMarkdown(run_.methods[0]);
  EXPECT_THAT(by_sequence, HasSubstr("| sequence | frames |"));
  EXPECT_THAT(by_sequence, HasSubstr("| both | 4 | 50.0% | 25.0% | 0.0% | 0.0% | 50.0% |\n\n"));
  EXPECT_THAT(by_sequence, Not(HasSubstr("| lefty |")));
  // The methods' own facts: a row per fact, a column per sequence (lefty has none).
  EXPECT_THAT(md, HasSubstr("| | both | lefty |\n|---|---:|---:|\n"
                            "| `hands.left.recovery_tried_frames` | 3 | - |\n"
                            "| `scale` | 1.235 | - |\n"));
  EXPECT_THAT(md, HasSubstr("## Two hands"));
  EXPECT_THAT(md, HasSubstr("| both | left | 4 | 30.00 | 0.0% | 0.0% | 50.0% | 50.0% | 2 | 40.00 | "
                            "20.00 | 2.00 |"));
  EXPECT_THAT(md, HasSubstr("| both | right | 0 | unscored (not tracked) |"));
  EXPECT_THAT(md, HasSubstr("own): both 0; 0 of 4 frames.\n"));  // the tracker
  EXPECT_THAT(md, HasSubstr("own): both 4; 4 of 4 frames.\n"));  // the swapper
  EXPECT_THAT(md, HasSubstr("## Hand side"));
  EXPECT_THAT(md, HasSubstr("| tracker | lefty | left | right **(differs)** |"));
  EXPECT_THAT(md, HasSubstr("sequence lefty is labelled left; the tracker tracked it as right"));
  const auto summary = nlohmann::json::parse(ReadText(out.path() / "summary.json"));
  const auto& left = summary["methods"]["tracker"]["sequences"]["both"]["hands"]["left"];
  EXPECT_DOUBLE_EQ(left["overlap"]["mean_error_mm"].get<double>(), 40);
  EXPECT_DOUBLE_EQ(left["overlap_ratio"].get<double>(), 2);
  EXPECT_DOUBLE_EQ(
      summary["methods"]["tracker"]["overall"]["hands"]["right"]["mean_error_mm"].get<double>(),
      10);
  const std::string csv = ReadText(out.path() / "per_frame.csv");
  EXPECT_THAT(csv, HasSubstr(",min_iou+iou_drop,"));
  EXPECT_THAT(
      csv,
      HasSubstr("silhouette_iou,iterations,alarms,failure_kind,side,right_error_mm,left_error_mm,"
                "hands_overlap_px\n"));
  EXPECT_THAT(csv, HasSubstr(",right,10.000,40.000,30\n"));  // tracker, both, frame 2
}

TEST_F(TwoHandEvalTest, ASavedTwoHandResultReadsBackWithItsHands) {
  TempFolder out("two_hand_eval_saved");
  const ResultOrigin origin{{{"fake", "tracker"}}, "hash", "program", "git", options_.read};
  const fs::path file = out.path() / "both.json";
  WriteSequenceResult(file, origin, run_.sequences[0], Run(0, "both"));
  const SavedResult saved = ReadSequenceResult(file, origin);
  ASSERT_TRUE(saved.run) << saved.mismatch;
  ASSERT_EQ(saved.run->run.hands.size(), 2u);
  EXPECT_NEAR(saved.run->run.hands[1].overlap.mean_error_mm, 40, 1e-9);
  EXPECT_EQ(saved.run->run.hands[1].other_side_errors_mm,
            run_.methods[0].sequences[0].hands[1].other_side_errors_mm);
  // The left hand's overlap frames (40 mm off) failed, and are read back as they failed.
  const std::vector<FailureKind>& kinds = run_.methods[0].sequences[0].hands[1].failure_kinds;
  EXPECT_NE(std::count(kinds.begin(), kinds.end(), FailureKind::kNone),
            static_cast<std::ptrdiff_t>(kinds.size()));
  EXPECT_EQ(saved.run->run.hands[1].failure_kinds, kinds);
  EXPECT_EQ(saved.run->run.hands[0].reported_frames, kFrames);
  ASSERT_TRUE(saved.run->run.frames[0].second_hand);
  EXPECT_EQ(saved.run->run.frames[0].side, HandSide::kRight);
}

// The tracker with hands.count = 2 as a method: a right hand of its own, the left second.
TEST(TwoHandTrackerMethod, ReportsBothHands) {
  TrackerConfig config;
  config.hands.count = 2;
  config.optimizer.iterations = 2;
  const CameraIntrinsics camera = testing_files::TinyCamera();
  const Method m = TrackerMethod(config);
  auto runner = m.start({"s", camera, 1});
  DepthImage depth;
  depth.width = camera.width, depth.height = camera.height;
  depth.depth_mm.assign(camera.width * camera.height, 0.0f);
  const MethodFrame f = runner->Step(depth);
  EXPECT_EQ(f.side, HandSide::kRight);
  ASSERT_TRUE(f.second_hand);
  ASSERT_TRUE(f.second_hand->model);
  EXPECT_EQ(f.second_hand->model->scales.side, HandSide::kLeft);
  EXPECT_TRUE(runner->Info().contains("hands"));
}

}  // namespace
}  // namespace handtrack::eval
