#include "eval/metrics.h"

#include <gtest/gtest.h>

#include "eval/failure_detection.h"

namespace handtrack::eval {
namespace {

datasets::LabelFrame Truth() {
  datasets::LabelFrame t;
  for (int i = 0; i < 6; ++i) t.point_mm[i] = Eigen::Vector3d(10.0 * i, 0, 300), t.valid[i] = true;
  return t;
}

TEST(Metrics, FrameErrorIsMeanOverValidFingertipsOnly) {
  datasets::LabelFrame truth = Truth();
  Fingertips est;
  for (int i = 0; i < 5; ++i) est[i] = truth.point_mm[i];
  est[0] += Eigen::Vector3d(3, 4, 0);              // 5 mm
  est[1] += Eigen::Vector3d(0, 0, 10);             // 10 mm
  truth.point_mm[5] = Eigen::Vector3d(1e3, 0, 0);  // the palm never counts
  EXPECT_DOUBLE_EQ(*FrameFingertipError(est, truth), 15.0 / 5);
  truth.valid[1] = false;  // a missing marker is left out, not scored as a position
  EXPECT_DOUBLE_EQ(*FrameFingertipError(est, truth), 5.0 / 4);
  for (int i = 0; i < 5; ++i) truth.valid[i] = false;
  EXPECT_FALSE(FrameFingertipError(est, truth).has_value());
}

// A failed frame is over 25 mm (25 itself is not); it was missed when recovery was not
// tried there; frames without labels are not scored.
TEST(Metrics, FailureDetectionCountsMissedFailures) {
  SequenceRun a, b;
  a.errors_mm = {10.0, 30.0, 25.0, std::nullopt, 60.0};
  a.frames.resize(5);
  a.frames[1].recovery_tried = true;
  a.frames[3].recovery_tried = true;  // unlabelled: not counted
  b.errors_mm = {40.0, 5.0};
  b.frames.resize(2);
  b.frames[1].recovery_tried = true;  // a false alarm, or a recovery that worked
  const FailureDetection d = ScoreFailureDetection({a, b});
  EXPECT_EQ(d.scored_frames, 6);
  EXPECT_EQ(d.failed, 3);
  EXPECT_EQ(d.failed_tried, 1);
  EXPECT_EQ(d.failed_missed, 2);
  EXPECT_EQ(FailureDetectionJson(d)["failed_recovery_not_tried"], 2);
}

TEST(Metrics, SequenceScoreHandComputed) {
  const std::vector<std::optional<double>> errors = {10.0, 18.0, 22.0, std::nullopt, 40.0};
  const SequenceScore s = ScoreSequence(errors, {1, 2, 3, 4, 100});
  EXPECT_EQ(s.frames, 5);
  EXPECT_EQ(s.valid_frames, 4);
  EXPECT_DOUBLE_EQ(s.mean_error_mm, 90.0 / 4);
  EXPECT_DOUBLE_EQ(s.pct_below[0], 25.0);  // < 15: 10
  EXPECT_DOUBLE_EQ(s.pct_below[1], 50.0);  // < 20: 10, 18
  EXPECT_DOUBLE_EQ(s.pct_below[2], 75.0);  // < 25: + 22
  EXPECT_DOUBLE_EQ(s.pct_below[3], 75.0);  // < 30
  EXPECT_DOUBLE_EQ(s.frame_ms_median, 3.0);
  EXPECT_NEAR(s.frame_ms_p95, 4 + 0.8 * 96, 1e-9);
}

TEST(Metrics, ThresholdIsStrictlyBelow) {
  const SequenceScore s = ScoreSequence({15.0, 14.999}, {1, 1});
  EXPECT_DOUBLE_EQ(s.pct_below[0], 50.0);
}

TEST(Metrics, OverallIsMeanOfSequencesAndOfFrames) {
  const std::vector<std::vector<std::optional<double>>> errors = {{10.0, 10.0, 10.0}, {40.0}};
  const std::vector<SequenceScore> seqs = {ScoreSequence(errors[0], {1, 1, 1}),
                                           ScoreSequence(errors[1], {3})};
  const OverallScore o = ScoreOverall(seqs, errors, {1, 1, 1, 3});
  EXPECT_DOUBLE_EQ(o.mean_error_mm, 25.0);
  EXPECT_DOUBLE_EQ(o.mean_error_mm_all_frames, 70.0 / 4);
  EXPECT_DOUBLE_EQ(o.frame_ms_median, 1.0);
}

}  // namespace
}  // namespace handtrack::eval
