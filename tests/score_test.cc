// Scoring predictions that another program wrote (eval/score.h): the prediction format's
// reader and writer, the labels read without depth (flat folder, Dexter layout without
// tof/), the fingertip joints and axes options, fewer and more prediction lines than
// frames, and eval then score giving the same numbers.
#include "eval/score.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "datasets/label_text.h"
#include "datasets/prediction_text.h"
#include "datasets/sequence_labels.h"
#include "eval/baseline.h"
#include "eval/tracker_method.h"
#include "eval/write_predictions.h"
#include "test_files.h"
#include "test_scenes.h"

namespace handtrack::eval {
namespace {

namespace fs = std::filesystem;
using datasets::LabelAxes;
using datasets::LabelFrame;
using testing::HasSubstr;
using testing_files::DataErrorOf;

// ---------------------------------------------------------------------------------------
// The prediction format

TEST(PredictionText, ReadsJointsPerLine) {
  const auto frames = datasets::ParsePredictionText("1 2 3  4 5 6\n\t-7.5 +8 9e1 10 11 12 \r\n\n\n",
                                                    "p.txt", /*min_joints=*/2);
  ASSERT_EQ(frames.size(), 2u);
  ASSERT_EQ(frames[1].size(), 2u);
  EXPECT_EQ(frames[0][1], Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(frames[1][0], Eigen::Vector3d(-7.5, 8, 90));  // blank lines at the end: allowed
  EXPECT_TRUE(datasets::ParsePredictionText("", "p.txt", 5).empty());
}

TEST(PredictionText, BadLinesNameTheFileLineAndProblem) {
  auto error = [](const std::string& text, int min_joints = 1) {
    return DataErrorOf([&] { datasets::ParsePredictionText(text, "p.txt", min_joints); });
  };
  EXPECT_THAT(error("1 2 3\n1 2 3 4\n"),
              HasSubstr("p.txt: line 2 (frame 1): 4 numbers, not a multiple of 3"));
  EXPECT_THAT(error("1 2 3 4 5 6\n", 5),
              HasSubstr("p.txt: line 1 (frame 0): 2 joints, but joint 5 is asked for"));
  EXPECT_THAT(error("1 2 3\n1 2 nan\n"),
              HasSubstr("p.txt: line 2 (frame 1): value \"nan\" (joint 1) is not finite"));
  EXPECT_THAT(error("1 2 3 4 5 -inf\n"), HasSubstr("line 1 (frame 0): value \"-inf\" (joint 2)"));
  EXPECT_THAT(error("1 2 3\n1,2,3\n"),
              HasSubstr("p.txt: line 2 (frame 1): cannot parse \"1,2,3\" as a number"));
  EXPECT_THAT(error("1 2 3\n\n1 2 3\n"), HasSubstr("p.txt: line 2 (frame 1): empty line"));
  EXPECT_THAT(error("1 2 3 4 5 6\n1 2 3\n"),
              HasSubstr("p.txt: line 2 (frame 1): 1 joints, but line 1 has 2"));
}

TEST(PredictionText, WrittenNumbersReadBackExactly) {
  const testing_files::TempFolder folder("score_test");
  const std::vector<datasets::JointsFrame> frames = {
      {{0.1, -1.0 / 3, 1e-7}, {123.456789012345678, 2.0 / 7, -0.0}},
      {{1e300, -4e-300, 5}, {6, 7, 8}}};
  const fs::path file = folder.path() / "p.txt";
  datasets::WritePredictionText(file, frames);
  const auto back = datasets::ReadPredictionText(file, 2);
  ASSERT_EQ(back.size(), frames.size());
  for (size_t f = 0; f < frames.size(); ++f)
    for (size_t j = 0; j < 2; ++j) EXPECT_EQ(back[f][j], frames[f][j]);
}

TEST(TipJoints, ParsesFiveJointNumbers) {
  EXPECT_EQ(ParseTipJoints("8,24,20,16,12"), (std::array<int, 5>{8, 24, 20, 16, 12}));
  for (const char* bad : {"1,2,3,4", "1,2,3,4,5,6", "0,1,2,3,4", "1,2,,3,4", "a,b,c,d,e",
                          "-1,2,3,4,5", "1,2,3,4,5,", ""})
    EXPECT_FALSE(ParseTipJoints(bad)) << bad;
}

// ---------------------------------------------------------------------------------------
// Labels without depth, scored

class ScoreLabelsTest : public testing::Test {
 protected:
  // Labels of `frames` frames for sequence `name`: point i of frame f at
  // (10 i + f, -20 + i, 300 + f); the last frame's ring tip is not annotated.
  static std::vector<LabelFrame> Labels(int frames) {
    std::vector<LabelFrame> labels(frames);
    for (int f = 0; f < frames; ++f) {
      for (int i = 0; i < datasets::kNumLabelPoints; ++i) {
        labels[f].point_mm[i] = {10.0 * i + f, -20.0 + i, 300.0 + f};
        labels[f].valid[i] = true;
      }
    }
    labels.back().valid[3] = false;
    return labels;
  }

  // The labels as predictions: 6 joints a frame, joint j = label point tips[j] ... in
  // `axes` (so that --pred-axes `axes` undoes it), the other joints far away.
  void WritePredictionFile(const std::string& name, const std::vector<LabelFrame>& labels,
                           std::array<int, 5> tips, LabelAxes axes, int joints = 24) {
    std::vector<datasets::JointsFrame> frames;
    for (const LabelFrame& l : labels) {
      datasets::JointsFrame f(joints, Eigen::Vector3d(900, 900, 900));
      for (int i = 0; i < 5; ++i) f[tips[i] - 1] = datasets::ApplyAxes(axes, l.point_mm[i]);
      frames.push_back(f);
    }
    fs::create_directories(pred_);
    datasets::WritePredictionText(pred_ / (name + ".txt"), frames);
  }

  ScoreOptions Options() const {
    ScoreOptions o;
    o.data_dir = data_;
    o.pred_dir = pred_;
    o.source_dir = HT_SOURCE_DIR;
    return o;
  }

  const testing_files::TempFolder folder_{"score_test"};
  const fs::path data_ = folder_.path() / "labels", pred_ = folder_.path() / "pred";
};

TEST_F(ScoreLabelsTest, FlatFolderOfLabelFilesWithTipsAndAxes) {
  fs::create_directories(data_);
  const std::array<int, 5> tips = {8, 24, 20, 16, 12};
  datasets::WritePos3D(data_ / "a.txt", Labels(4));
  datasets::WritePos3D(data_ / "b.txt", Labels(3));
  WritePredictionFile("a", Labels(4), tips, LabelAxes::kNegateX);
  WritePredictionFile("b", Labels(3), tips, LabelAxes::kNegateX);
  EXPECT_TRUE(datasets::IsFlatLabelFolder(data_));
  EXPECT_EQ(datasets::ListLabelSequences(data_), (std::vector<std::string>{"a", "b"}));

  ScoreOptions options = Options();
  options.tips_1based = tips;
  options.pred_axes = LabelAxes::kNegateX;
  const EvalRun run = ScorePredictions(options);
  ASSERT_EQ(run.methods.size(), 1u);
  const MethodRun& m = run.methods[0];
  EXPECT_EQ(m.name, "pred");  // the folder's name
  ASSERT_EQ(m.sequences.size(), 2u);
  EXPECT_EQ(m.sequences[0].score.frames, 4);
  EXPECT_EQ(m.sequences[0].score.valid_frames, 4);
  EXPECT_NEAR(m.overall.mean_error_mm, 0, 1e-12);
  EXPECT_FALSE(m.sequences[0].tip_errors_mm[3][3].has_value());  // not annotated
  ASSERT_EQ(run.sequences.size(), 2u);
  EXPECT_TRUE(run.sequences[0].axis_check.without_depth);
  EXPECT_EQ(run.sequences[0].axis_check.chosen, LabelAxes::kAsIs);
  EXPECT_EQ(run.sequences[0].label_frames, 4);
  ASSERT_TRUE(run.predictions);
  EXPECT_EQ(run.predictions->tips_1based, tips);

  // Any other axes: the check has teeth.
  for (LabelAxes wrong : {LabelAxes::kAsIs, LabelAxes::kNegateY, LabelAxes::kNegateXY}) {
    options.pred_axes = wrong;
    EXPECT_GT(ScorePredictions(options).methods[0].overall.mean_error_mm, 1.0);
  }
  // Labels read with x and y negated: the predictions then differ from them by y only.
  options.label_axes = LabelAxes::kNegateXY;
  options.pred_axes = LabelAxes::kNegateY;
  const EvalRun again = ScorePredictions(options);
  EXPECT_NEAR(again.methods[0].overall.mean_error_mm, 0, 1e-12);
  EXPECT_TRUE(again.sequences[0].axis_check.overridden);
}

TEST_F(ScoreLabelsTest, DexterLayoutWithoutDepth) {
  fs::create_directories(data_ / "seq" / "annotations");
  datasets::WritePos3D(data_ / "seq" / "annotations" / "Pos3D.txt", Labels(5));
  WritePredictionFile("seq", Labels(5), kDefaultTipJoints, LabelAxes::kAsIs, 5);
  EXPECT_FALSE(datasets::IsFlatLabelFolder(data_));
  const datasets::SequenceLabels labels = datasets::ReadSequenceLabels(data_, "seq");
  EXPECT_EQ(labels.labels.size(), 5u);
  EXPECT_TRUE(labels.axis_check.without_depth);
  const EvalRun run = ScorePredictions(Options());
  EXPECT_NEAR(run.methods[0].overall.mean_error_mm, 0, 1e-12);
  EXPECT_TRUE(run.warnings.empty());
}

TEST_F(ScoreLabelsTest, MissingLabelsOrPredictionsAreNamed) {
  fs::create_directories(data_);
  datasets::WritePos3D(data_ / "a.txt", Labels(2));
  EXPECT_THAT(DataErrorOf([&] { datasets::ReadSequenceLabels(data_, "zz"); }),
              HasSubstr("sequence zz: no labels: neither " +
                        (data_ / "zz" / "annotations" / "Pos3D.txt").string() + " nor " +
                        (data_ / "zz.txt").string() + " exists"));
  fs::create_directories(pred_);
  EXPECT_THAT(DataErrorOf([&] { ScorePredictions(Options()); }),
              HasSubstr("sequence a: no predictions: none of " + (pred_ / "a.txt").string() + ", " +
                        (pred_ / "right" / "a.txt").string() + " and " +
                        (pred_ / "left" / "a.txt").string() + " exists"));
  // A hand without a side and one with a side: which to score is not known.
  auto Predictions = [](int frames) {
    return std::vector(frames, datasets::JointsFrame(5, Eigen::Vector3d(0, 0, 300)));
  };
  datasets::WritePredictionText(pred_ / "a.txt", Predictions(2));
  fs::create_directories(pred_ / "left");
  datasets::WritePredictionText(pred_ / "left" / "a.txt", Predictions(2));
  EXPECT_THAT(DataErrorOf([&] { ScorePredictions(Options()); }),
              HasSubstr("sequence a: predictions both in " + (pred_ / "a.txt").string() +
                        " and in " + (pred_ / "left" / "a.txt").string()));
  // Two hands of different lengths.
  fs::remove(pred_ / "a.txt");
  fs::create_directories(pred_ / "right");
  datasets::WritePredictionText(pred_ / "right" / "a.txt", Predictions(1));
  EXPECT_THAT(
      DataErrorOf([&] { ScorePredictions(Options()); }),
      HasSubstr("sequence a: " + (pred_ / "right" / "a.txt").string() +
                " has 1 prediction lines but " + (pred_ / "left" / "a.txt").string() + " has 2"));
  const testing_files::TempFolder empty("score_test_empty");
  EXPECT_THAT(DataErrorOf([&] { datasets::ListLabelSequences(empty.path()); }),
              HasSubstr("no labels found"));
}

TEST_F(ScoreLabelsTest, FewerLinesWarnMoreLinesFail) {
  fs::create_directories(data_);
  datasets::WritePos3D(data_ / "a.txt", Labels(6));
  datasets::WritePos3D(data_ / "b.txt", Labels(3));
  WritePredictionFile("a", Labels(4), kDefaultTipJoints, LabelAxes::kAsIs);
  WritePredictionFile("b", Labels(3), kDefaultTipJoints, LabelAxes::kAsIs);
  WritePredictionFile("stray", Labels(3), kDefaultTipJoints, LabelAxes::kAsIs);
  const EvalRun run = ScorePredictions(Options());
  ASSERT_EQ(run.sequences[0].warnings.size(), 1u);
  EXPECT_THAT(run.sequences[0].warnings[0],
              HasSubstr("sequence a: " + (pred_ / "a.txt").string() +
                        " has 4 prediction lines for 6 label frames; frames 4-5 left unscored"));
  EXPECT_EQ(run.methods[0].sequences[0].score.frames, 4);  // scored on the lines it has
  EXPECT_EQ(run.sequences[0].label_frames, 6);
  EXPECT_TRUE(run.sequences[1].warnings.empty());
  ASSERT_EQ(run.warnings.size(), 1u);
  EXPECT_THAT(run.warnings[0], HasSubstr("no sequence in the dataset, not scored: stray"));

  WritePredictionFile("b", Labels(5), kDefaultTipJoints, LabelAxes::kAsIs);
  EXPECT_THAT(DataErrorOf([&] { ScorePredictions(Options()); }),
              HasSubstr((pred_ / "b.txt").string() +
                        ": line 4: 5 prediction lines, but sequence b has 3 label frames (0-2)"));
  // A joint asked for by --tips that the lines do not have.
  WritePredictionFile("b", Labels(3), kDefaultTipJoints, LabelAxes::kAsIs, 5);
  ScoreOptions options = Options();
  options.sequences = {"b"};
  options.tips_1based = {1, 2, 3, 4, 6};
  EXPECT_THAT(DataErrorOf([&] { ScorePredictions(options); }),
              HasSubstr((pred_ / "b.txt").string() +
                        ": line 1 (frame 0): 5 joints, but joint 6 is asked for"));
}

// ---------------------------------------------------------------------------------------
// eval, then score: the same numbers

// A Dexter-layout dataset of the tracker's own hand model moving sideways, its labels
// written with x and y negated, so that the reader's axis check must choose neg-xy, for
// eval and for score alike.
class EvalThenScoreTest : public testing::Test {
 protected:
  void WriteSequence(const std::string& name, int frames, double x0) {
    const CameraIntrinsics camera = Senz3dIntrinsics();
    const HandModel model = MakeHandModel();
    const fs::path dir = data_ / name;
    fs::create_directories(dir / "tof" / "depth");
    fs::create_directories(dir / "annotations");
    std::vector<LabelFrame> labels;
    for (int f = 0; f < frames; ++f) {
      const HandPose theta = testing_scenes::OpenHandAt(x0 + 3.0 * f, 60, 350);
      const auto tips = ModelFingertips(model, ForwardKinematics(model.shape, theta));
      LabelFrame label;
      for (int i = 0; i < kNumFingers; ++i) {
        label.point_mm[i] = datasets::ApplyAxes(LabelAxes::kNegateXY, tips[i]);
        label.valid[i] = true;
      }
      if (f == 2) label.valid[1] = false;  // a missing marker
      labels.push_back(label);
      testing_files::WriteDepthFrame(
          dir / "tof" / "depth" / ("depth_" + std::to_string(f) + ".png"),
          testing_scenes::PaintModel(model, theta, camera));
    }
    datasets::WritePos3D(dir / "annotations" / "Pos3D.txt", labels);
  }

  const testing_files::TempFolder folder_{"score_test"};
  const fs::path data_ = folder_.path() / "data", out_ = folder_.path() / "out";
};

void ExpectSameScores(const MethodRun& evaluated, const MethodRun& scored) {
  ASSERT_EQ(evaluated.sequences.size(), scored.sequences.size());
  for (size_t s = 0; s < evaluated.sequences.size(); ++s) {
    const SequenceRun &e = evaluated.sequences[s], &c = scored.sequences[s];
    SCOPED_TRACE(evaluated.name + " " + e.name);
    EXPECT_EQ(e.name, c.name);
    ASSERT_EQ(e.errors_mm.size(), c.errors_mm.size());
    for (size_t f = 0; f < e.errors_mm.size(); ++f) {
      ASSERT_EQ(e.errors_mm[f].has_value(), c.errors_mm[f].has_value()) << "frame " << f;
      if (e.errors_mm[f]) {
        EXPECT_DOUBLE_EQ(*e.errors_mm[f], *c.errors_mm[f]) << "frame " << f;
      }
      for (int i = 0; i < 5; ++i) {
        ASSERT_EQ(e.tip_errors_mm[f][i].has_value(), c.tip_errors_mm[f][i].has_value());
        if (e.tip_errors_mm[f][i]) {
          EXPECT_DOUBLE_EQ(*e.tip_errors_mm[f][i], *c.tip_errors_mm[f][i]);
        }
      }
    }
    EXPECT_EQ(e.score.frames, c.score.frames);
    EXPECT_EQ(e.score.valid_frames, c.score.valid_frames);
    EXPECT_DOUBLE_EQ(e.score.mean_error_mm, c.score.mean_error_mm);
    for (int k = 0; k < 4; ++k) EXPECT_DOUBLE_EQ(e.score.pct_below[k], c.score.pct_below[k]);
  }
  EXPECT_DOUBLE_EQ(evaluated.overall.mean_error_mm, scored.overall.mean_error_mm);
  EXPECT_DOUBLE_EQ(evaluated.overall.mean_error_mm_all_frames,
                   scored.overall.mean_error_mm_all_frames);
}

TEST_F(EvalThenScoreTest, WrittenPredictionsScoreTheSame) {
  WriteSequence("left", 6, -30);
  WriteSequence("right", 5, 10);
  EvalOptions eval_options;
  eval_options.data_dir = data_;
  eval_options.source_dir = HT_SOURCE_DIR;
  eval_options.progress = false;
  const TrackerConfig config;
  const EvalRun evaluated = RunEvaluation(
      eval_options, {TrackerMethod(config),
                     RestPoseBaseline(config.preprocess.near_mm, config.preprocess.far_mm)});
  ASSERT_EQ(evaluated.sequences[0].axis_check.chosen, LabelAxes::kNegateXY);
  WritePredictions(evaluated, out_);

  // A copy of the labels alone, with no depth: the axes must then be given.
  const fs::path labels_only = folder_.path() / "labels_only";
  for (const char* seq : {"left", "right"}) {
    fs::create_directories(labels_only / seq / "annotations");
    fs::copy_file(data_ / seq / "annotations" / "Pos3D.txt",
                  labels_only / seq / "annotations" / "Pos3D.txt");
  }
  for (const MethodRun& m : evaluated.methods) {
    ScoreOptions options;
    options.data_dir = data_;
    options.pred_dir = out_ / "predictions" / m.name;
    options.source_dir = HT_SOURCE_DIR;
    const EvalRun scored = ScorePredictions(options);
    EXPECT_EQ(scored.methods[0].name, m.name);
    EXPECT_EQ(scored.dataset_hash, evaluated.dataset_hash);
    EXPECT_EQ(scored.sequences[1].axis_check.chosen, LabelAxes::kNegateXY);  // checked on depth
    ExpectSameScores(m, scored.methods[0]);

    options.data_dir = labels_only;
    options.label_axes = LabelAxes::kNegateXY;
    ExpectSameScores(m, ScorePredictions(options).methods[0]);
  }
}

}  // namespace
}  // namespace handtrack::eval
