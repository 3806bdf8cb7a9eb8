#include "eval/regression.h"

#include <gtest/gtest.h>

namespace handtrack::eval {
namespace {

EvalRun FakeRun(double error_a, double error_b, double frame_ms) {
  EvalRun run;
  MethodRun m;
  m.name = "tracker";
  for (auto [name, error] : {std::pair{"a", error_a}, {"b", error_b}}) {
    SequenceRun s;
    s.name = name;
    s.score.mean_error_mm = error;
    m.sequences.push_back(s);
  }
  m.overall.frame_ms_median = frame_ms;
  run.methods.push_back(m);
  return run;
}

TEST(Regression, LimitIsOneMillimetreOrTenPercentWhicheverIsLarger) {
  const nlohmann::json reference = RegressionReference(FakeRun(5.0, 20.0, 4.0), 150);
  EXPECT_TRUE(CompareWithReference(FakeRun(5.9, 21.9, 4.0), reference).passed);  // +0.9 mm, +9.5%
  const RegressionCheck small =
      CompareWithReference(FakeRun(6.1, 20.0, 4.0), reference);  // +1.1 mm on 5 mm
  EXPECT_FALSE(small.passed);
  ASSERT_EQ(small.failures.size(), 1u);
  EXPECT_EQ(small.failures[0].rfind("a ", 0), 0u) << small.failures[0];  // names the sequence
  EXPECT_FALSE(CompareWithReference(FakeRun(5.0, 22.1, 4.0), reference).passed);  // +10.5% on 20 mm
}

TEST(Regression, FrameTimeFailsOnlyBeyondThreeTimes) {
  const nlohmann::json reference = RegressionReference(FakeRun(5.0, 20.0, 4.0), 150);
  EXPECT_TRUE(CompareWithReference(FakeRun(5.0, 20.0, 11.9), reference).passed);
  EXPECT_FALSE(CompareWithReference(FakeRun(5.0, 20.0, 12.1), reference).passed);
}

TEST(Regression, MissingReferenceSequenceFails) {
  nlohmann::json reference = RegressionReference(FakeRun(5.0, 20.0, 4.0), 150);
  reference["sequences"].erase("b");
  EXPECT_FALSE(CompareWithReference(FakeRun(5.0, 20.0, 4.0), reference).passed);
}

}  // namespace
}  // namespace handtrack::eval
