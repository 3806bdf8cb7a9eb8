// The accuracy regression's comparison (eval/regression.h): each way a run can differ from
// its reference fails, and the failure names the cause and the sequence.
#include "eval/regression.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

namespace handtrack::eval {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr int kFrames = 150;  // --frames of the fake runs
constexpr const char* kHash = "fnv1a64w:0123456789abcdef";

struct FakeSequence {
  std::string name;
  double mean_error_mm;
  int frames = kFrames;
};

EvalRun FakeRun(const std::vector<FakeSequence>& sequences, double frame_ms = 4.0) {
  EvalRun run;
  run.dataset = "regression_data";
  run.dataset_hash = kHash;
  run.git = "0123456789ab";
  MethodRun m;
  m.name = "tracker";
  for (const FakeSequence& fake : sequences) {
    SequenceRun s;
    s.name = fake.name;
    s.frames.resize(fake.frames);
    s.score.frames = fake.frames;
    s.score.mean_error_mm = fake.mean_error_mm;
    m.sequences.push_back(s);
  }
  m.overall.frame_ms_median = frame_ms;
  run.methods.push_back(m);
  return run;
}

EvalRun FakeRun(double error_a, double error_b, double frame_ms = 4.0) {
  return FakeRun({{"a", error_a}, {"b", error_b}}, frame_ms);
}

const nlohmann::json& Reference() {
  static const nlohmann::json reference = RegressionReference(FakeRun(5.0, 20.0), kFrames);
  return reference;
}

RegressionCheck Compare(const EvalRun& run, const nlohmann::json& reference = Reference(),
                        int frames = kFrames) {
  return CompareWithReference(run, frames, reference);
}

TEST(RegressionReference, RecordsEverythingTheComparisonNeeds) {
  const nlohmann::json& r = Reference();
  EXPECT_EQ(r.at("method"), "tracker");
  EXPECT_EQ(r.at("git"), "0123456789ab");
  EXPECT_EQ(r.at("dataset"), "regression_data");
  EXPECT_EQ(r.at("dataset_hash"), kHash);
  EXPECT_EQ(r.at("frames_per_sequence"), kFrames);
  EXPECT_EQ(r.at("frame_ms_median"), 4.0);
  EXPECT_EQ(r.at("sequences").size(), 2u);
  EXPECT_EQ(r.at("sequences").at("a").at("frames"), kFrames);
  EXPECT_EQ(r.at("sequences").at("a").at("mean_error_mm"), 5.0);
  EXPECT_EQ(r.at("sequences").at("b").at("mean_error_mm"), 20.0);
}

TEST(Regression, TheSameRunPasses) {
  const RegressionCheck check = Compare(FakeRun(5.0, 20.0));
  EXPECT_TRUE(check.passed);
  EXPECT_TRUE(check.failures.empty());
  // A line per sequence, the dataset hash and the frame time.
  EXPECT_EQ(check.lines.size(), 4u);
}

TEST(Regression, ErrorWithinThreeTenthsOfAMillimetreEitherWayPasses) {
  for (const double change : {0.29, -0.29}) {
    const RegressionCheck check = Compare(FakeRun(5.0 + change, 20.0 - change));
    EXPECT_TRUE(check.passed) << change << ": " << testing::PrintToString(check.failures);
  }
}

TEST(Regression, ErrorRiseOfMoreThanThreeTenthsFails) {
  const RegressionCheck check = Compare(FakeRun(5.31, 20.0));
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.failures, ElementsAre(AllOf(StartsWith("a "), HasSubstr("mean error rose"),
                                                HasSubstr("+0.31"))));
}

// The run is deterministic: an improvement is a change too, and updates the reference.
TEST(Regression, ErrorFallOfMoreThanThreeTenthsFails) {
  const RegressionCheck check = Compare(FakeRun(5.0, 19.69));
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.failures,
              ElementsAre(AllOf(StartsWith("b "), HasSubstr("mean error fell"), HasSubstr("-0.31"),
                                HasSubstr("update the reference"))));
}

TEST(Regression, NonFiniteErrorFails) {
  const RegressionCheck check = Compare(FakeRun(std::numeric_limits<double>::quiet_NaN(), 20.0));
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.failures, ElementsAre(AllOf(StartsWith("a "), HasSubstr("not a number"))));
}

TEST(Regression, LimitIsAField) {
  RegressionLimits limits;
  EXPECT_EQ(limits.error_abs_mm, 0.3);
  limits.error_abs_mm = 1.0;
  EXPECT_TRUE(CompareWithReference(FakeRun(5.9, 19.1), kFrames, Reference(), limits).passed);
}

TEST(Regression, DatasetHashDifferenceFails) {
  EvalRun run = FakeRun(5.0, 20.0);
  run.dataset_hash = "fnv1a64w:fedcba9876543210";
  const RegressionCheck check = Compare(run);
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.failures, ElementsAre(AllOf(HasSubstr("dataset hash fnv1a64w:fedcba9876543210"),
                                                HasSubstr(std::string("reference's ") + kHash))));
}

TEST(Regression, MethodDifferenceFails) {
  EvalRun run = FakeRun(5.0, 20.0);
  run.methods[0].name = "baseline";
  EXPECT_THAT(Compare(run).failures,
              ElementsAre(AllOf(HasSubstr("method 'baseline'"), HasSubstr("'tracker'"))));
}

TEST(Regression, SequenceMissingFromTheRunFails) {
  const RegressionCheck check = Compare(FakeRun({{"a", 5.0}}));
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.failures,
              ElementsAre(AllOf(StartsWith("b: "), HasSubstr("missing from the run"))));
}

TEST(Regression, ExtraSequenceInTheRunFails) {
  const RegressionCheck check = Compare(FakeRun({{"a", 5.0}, {"b", 20.0}, {"c", 7.0}}));
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.failures, ElementsAre(AllOf(StartsWith("c: "), HasSubstr("extra sequence"),
                                                HasSubstr("not in the reference"))));
}

TEST(Regression, FrameCountDifferenceFails) {
  // Fewer frames (a sequence cut short), with the same error: still a failure.
  const RegressionCheck check = Compare(FakeRun({{"a", 5.0}, {"b", 20.0, kFrames - 1}}));
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.failures, ElementsAre(AllOf(StartsWith("b: "), HasSubstr("frame count 149"),
                                                HasSubstr("reference's 150"))));
}

TEST(Regression, FramesPerSequenceDifferenceFails) {
  const RegressionCheck check = Compare(FakeRun(5.0, 20.0), Reference(), /*frames=*/100);
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.failures,
              ElementsAre(AllOf(HasSubstr("frames per sequence"), HasSubstr("--frames 100"),
                                HasSubstr("reference's 150"))));
}

TEST(Regression, FrameTimeFailsOnlyBeyondThreeTimes) {
  EXPECT_TRUE(Compare(FakeRun(5.0, 20.0, 11.9)).passed);
  const RegressionCheck check = Compare(FakeRun(5.0, 20.0, 12.1));
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.failures,
              ElementsAre(AllOf(StartsWith("frame time median 12.10 ms"), HasSubstr("REGRESSED"))));
}

// A reference written before the per-sequence frame counts were recorded (the format of
// results/synthdexter/regression.json as made at 93afae9): a failure that says what to do.
TEST(Regression, ReferenceWithoutFrameCountsFailsWithAMessage) {
  const nlohmann::json old = nlohmann::json::parse(R"({
    "dataset": "regression_data",
    "dataset_hash": "fnv1a64w:0123456789abcdef",
    "frame_ms_median": 4.0,
    "frames_per_sequence": 150,
    "git": "93afae9dbdc0",
    "method": "tracker",
    "sequences": {"a": {"mean_error_mm": 5.0}, "b": {"mean_error_mm": 20.0}}
  })");
  const RegressionCheck check = Compare(FakeRun(5.0, 20.0), old);
  EXPECT_FALSE(check.passed);
  EXPECT_THAT(check.failures, ElementsAre(AllOf(HasSubstr("no per-sequence frame counts"),
                                                HasSubstr("regenerate it with --update"))));
}

TEST(Regression, MalformedReferenceFailsWithoutThrowing) {
  for (const char* text : {R"([])", R"({"sequences": 3})", R"({"sequences": {}})",
                           R"({"sequences": {"a": {"frames": 150, "mean_error_mm": "5"}}})"}) {
    SCOPED_TRACE(text);
    RegressionCheck check;
    EXPECT_NO_THROW(check = Compare(FakeRun(5.0, 20.0), nlohmann::json::parse(text)));
    EXPECT_FALSE(check.passed);
    EXPECT_FALSE(check.failures.empty());
  }
}

}  // namespace
}  // namespace handtrack::eval
