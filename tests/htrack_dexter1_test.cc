// A real peer on the real Dexter 1: htrack's published outputs (datasets/htrack_dexter1/)
// scored against the vendored labels (datasets/dexter1_annotations/) must reproduce its
// authors' own per-frame, per-fingertip errors (honline_errors_htrack.txt) to 1e-3 mm
// wherever the label is valid: an independent check of the metric, the fingertip joints
// and the axes. The same comparison with the wrong axes must fail, so the check has teeth.
// And the committed results/htrack_dexter1/summary.json, which every report reads, must be
// what `handtrack score` writes today.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "eval/published_results.h"
#include "eval/score.h"
#include "test_files.h"

namespace handtrack::eval {
namespace {

namespace fs = std::filesystem;
using datasets::LabelAxes;

const fs::path kSource = HT_SOURCE_DIR;
const fs::path kAuthorsErrors = kSource / "datasets/htrack_dexter1/honline_errors_htrack.txt";
// The order in which the authors' script concatenated the sequences.
const std::vector<std::string> kAuthorsOrder = {"adbadd",     "flexex1",    "pinch", "fingercount",
                                                "tigergrasp", "fingerwave", "random"};
constexpr double kToleranceMm = 1e-3;
constexpr size_t kAuthorsLines = 3155;

ScoreOptions HtrackOptions(LabelAxes pred_axes) {
  ScoreOptions o;
  o.data_dir = kSource / "datasets/dexter1_annotations";
  o.pred_dir = kSource / "datasets/htrack_dexter1/htrack";
  o.name = "htrack";
  o.tips_1based = {8, 24, 20, 16, 12};  // the authors' script's fingertips
  o.pred_axes = pred_axes;
  o.source_dir = kSource;
  return o;
}

std::vector<std::array<double, 5>> AuthorsErrors() {
  std::ifstream in(kAuthorsErrors);
  EXPECT_TRUE(in) << kAuthorsErrors;
  std::vector<std::array<double, 5>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::array<double, 5> row{};
    for (double& v : row) fields >> v;
    EXPECT_TRUE(fields) << kAuthorsErrors << " line " << rows.size() + 1;
    rows.push_back(row);
  }
  return rows;
}

struct Comparison {
  size_t lines = 0;            // authors' lines walked
  size_t compared = 0;         // entries with a valid label
  size_t marker_skipped = 0;   // entries whose label is missing (the authors' are huge there)
  size_t marker_disagree = 0;  // label missing here but a plain number in the authors' file
  double worst_mm = 0;         // the largest |ours - theirs| over the compared entries
  std::string worst_where;
};

// Ours against the authors', in their order, frame by frame and finger by finger.
Comparison Compare(const EvalRun& run) {
  std::map<std::string, const SequenceRun*> by_name;
  for (const SequenceRun& s : run.methods.at(0).sequences) by_name[s.name] = &s;
  const auto authors = AuthorsErrors();
  Comparison c;
  for (const std::string& name : kAuthorsOrder) {
    const SequenceRun& s = *by_name.at(name);
    for (size_t f = 0; f < s.tip_errors_mm.size(); ++f, ++c.lines) {
      if (c.lines >= authors.size()) return c;
      for (int i = 0; i < 5; ++i) {
        const double theirs = authors[c.lines][i];
        if (!s.tip_errors_mm[f][i]) {
          ++c.marker_skipped;
          c.marker_disagree += theirs < 1e6;  // the marker 3.2001e7 makes theirs huge
          continue;
        }
        ++c.compared;
        const double d = std::abs(*s.tip_errors_mm[f][i] - theirs);
        if (d > c.worst_mm) {
          c.worst_mm = d;
          c.worst_where = name + " frame " + std::to_string(f) + " finger " + std::to_string(i);
        }
      }
    }
  }
  return c;
}

TEST(HtrackDexter1, ReproducesTheAuthorsErrors) {
  const EvalRun run = ScorePredictions(HtrackOptions(LabelAxes::kNegateX));
  const Comparison c = Compare(run);
  EXPECT_EQ(c.lines, kAuthorsLines);
  EXPECT_EQ(AuthorsErrors().size(), kAuthorsLines);
  EXPECT_EQ(c.compared + c.marker_skipped, 5 * kAuthorsLines);
  EXPECT_EQ(c.marker_skipped, 388u);  // the labels' missing markers in the scored frames
  EXPECT_EQ(c.marker_disagree, 0u);
  EXPECT_LE(c.worst_mm, kToleranceMm) << "at " << c.worst_where;
}

// The axes in another common frame (the labels in the project's camera frame, neg-xy;
// htrack then differs from them by y): the same errors.
TEST(HtrackDexter1, SameErrorsInTheCameraFrame) {
  ScoreOptions options = HtrackOptions(LabelAxes::kNegateY);
  options.label_axes = LabelAxes::kNegateXY;
  const Comparison c = Compare(ScorePredictions(options));
  EXPECT_EQ(c.lines, kAuthorsLines);
  EXPECT_LE(c.worst_mm, kToleranceMm) << "at " << c.worst_where;
}

// The check can fail: with any other prediction axes the errors are far from the authors'.
TEST(HtrackDexter1, WrongAxesDoNotReproduceThem) {
  for (LabelAxes wrong : {LabelAxes::kAsIs, LabelAxes::kNegateY, LabelAxes::kNegateXY}) {
    const Comparison c = Compare(ScorePredictions(HtrackOptions(wrong)));
    EXPECT_GT(c.worst_mm, 50.0) << datasets::LabelAxesName(wrong);
  }
  // Nor do the wrong fingertip joints (the first five, the default).
  ScoreOptions options = HtrackOptions(LabelAxes::kNegateX);
  options.tips_1based = kDefaultTipJoints;
  EXPECT_GT(Compare(ScorePredictions(options)).worst_mm, 10.0);
}

// results/htrack_dexter1/summary.json, which every report's "Published results" table
// reads, is what scoring gives now (regenerate with make htrack-dexter1).
TEST(HtrackDexter1, CommittedSummaryIsCurrent) {
  const nlohmann::json committed = ReadReferenceJson(kSource / kHtrackReferenceFile);
  ASSERT_FALSE(committed.empty()) << kHtrackReferenceFile << " is missing: make htrack-dexter1";
  const EvalRun run = ScorePredictions(HtrackOptions(LabelAxes::kNegateX));
  SCOPED_TRACE(std::string(kHtrackReferenceFile) + " is stale: make htrack-dexter1");
  EXPECT_EQ(committed.value("dataset_hash", ""), run.dataset_hash);
  EXPECT_EQ(committed.value("method", ""), "htrack");
  EXPECT_EQ(committed["predictions"]["pred_axes"], "neg-x");
  EXPECT_EQ(committed["predictions"]["tips_1based"], nlohmann::json({8, 24, 20, 16, 12}));
  const MethodRun& m = run.methods[0];
  ASSERT_EQ(committed["sequences"].size(), m.sequences.size());
  for (const SequenceRun& s : m.sequences) {
    SCOPED_TRACE(s.name);
    const nlohmann::json& c = committed["sequences"][s.name];
    EXPECT_EQ(c["frames"], s.score.frames);
    EXPECT_EQ(c["valid_frames"], s.score.valid_frames);
    EXPECT_NEAR(c["mean_error_mm"].get<double>(), s.score.mean_error_mm, 1e-9);
    for (size_t k = 0; k < kErrorThresholdsMm.size(); ++k) {
      EXPECT_NEAR(c["pct_below_mm"][std::to_string(kErrorThresholdsMm[k])].get<double>(),
                  s.score.pct_below[k], 1e-9);
    }
  }
  EXPECT_NEAR(committed["overall"]["mean_error_mm"].get<double>(), m.overall.mean_error_mm, 1e-9);
}

}  // namespace
}  // namespace handtrack::eval
