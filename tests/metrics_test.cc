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
  const FailureDetection d = ScoreFailureDetection(std::vector<SequenceRun>{a, b});
  EXPECT_EQ(d.scored_frames, 6);
  EXPECT_EQ(d.failed, 3);
  EXPECT_EQ(d.failed_tried, 1);
  EXPECT_EQ(d.failed_missed, 2);
  EXPECT_EQ(FailureDetectionJson(d)["failed_recovery_not_tried"], 2);
}

// Labels of an open hand, tips 40 mm apart across it; the estimate made from them.
datasets::LabelFrame OpenHandLabels() {
  datasets::LabelFrame l;
  for (int k = 0; k < 5; ++k)
    l.point_mm[k] = {40.0 * k, -100.0 + (k == 0 ? 60 : 0), 300}, l.valid[k] = true;
  return l;
}

Fingertips Renamed(const datasets::LabelFrame& l, const std::array<int, 5>& order,
                   const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  Fingertips t;
  for (int k = 0; k < 5; ++k) t[k] = l.point_mm[order[k]] + offset;
  return t;
}

// A failed frame's kind is what explains most of its error: the tips named wrong (the
// mirror order, or another), or all of them moved; a frame within 25 mm has none.
TEST(Metrics, FailureKindsSayHowAFrameFailed) {
  const datasets::LabelFrame l = OpenHandLabels();
  const Eigen::Vector3d small(3, -2, 4);
  EXPECT_EQ(ClassifyFailure(Renamed(l, {0, 1, 2, 3, 4}, small), l), FailureKind::kNone);
  EXPECT_EQ(ClassifyFailure(Renamed(l, {4, 3, 2, 1, 0}, small), l), FailureKind::kMirrored);
  // Each finger one place over (the little finger where the index is): misnamed.
  EXPECT_EQ(ClassifyFailure(Renamed(l, {0, 2, 3, 4, 1}, small), l), FailureKind::kMisnamed);
  // The whole hand 60 mm down the arm: displaced.
  EXPECT_EQ(ClassifyFailure(Renamed(l, {0, 1, 2, 3, 4}, {0, 60, 0}), l), FailureKind::kDisplaced);
  // The hand mirrored and 20 mm off: the renaming halves the error, the offset does not.
  EXPECT_EQ(ClassifyFailure(Renamed(l, {4, 3, 2, 1, 0}, {0, 20, 0}), l), FailureKind::kMirrored);
  // Tips scattered: neither explains it.
  Fingertips scattered = Renamed(l, {0, 1, 2, 3, 4});
  scattered[0] += Eigen::Vector3d(0, 0, 90), scattered[2] += Eigen::Vector3d(0, 80, 0);
  scattered[4] += Eigen::Vector3d(-70, 0, -40);
  EXPECT_EQ(ClassifyFailure(scattered, l), FailureKind::kOther);
  // A failed frame without all five tips labelled cannot be read: other.
  datasets::LabelFrame partial = l;
  partial.valid[3] = false;
  EXPECT_EQ(ClassifyFailure(Renamed(l, {0, 1, 2, 3, 4}, {0, 60, 0}), partial), FailureKind::kOther);
  datasets::LabelFrame none;
  EXPECT_EQ(ClassifyFailure(Renamed(l, {4, 3, 2, 1, 0}), none), FailureKind::kNone);
  for (int k = 0; k < kNumFailureKinds; ++k) {
    const auto kind = static_cast<FailureKind>(k);
    EXPECT_EQ(FailureKindOf(FailureKindName(kind)), kind);
  }
  EXPECT_FALSE(FailureKindOf("flipped"));
}

// The failed frames are counted by kind, each kind's errors as its part of the mean
// error over the scored frames.
TEST(Metrics, FailureDetectionCountsTheKinds) {
  SequenceRun a;
  a.errors_mm = {10.0, 30.0, 50.0, std::nullopt};
  a.frames.resize(4);
  a.failure_kinds = {FailureKind::kNone, FailureKind::kMirrored, FailureKind::kOther,
                     FailureKind::kNone};
  const FailureDetection d = ScoreFailureDetection(std::vector<SequenceRun>{a});
  EXPECT_EQ(d.kinds[static_cast<int>(FailureKind::kMirrored)], 1);
  EXPECT_EQ(d.kinds[static_cast<int>(FailureKind::kOther)], 1);
  EXPECT_EQ(d.kinds[static_cast<int>(FailureKind::kDisplaced)], 0);
  EXPECT_DOUBLE_EQ(d.kinds_mean_error_mm[static_cast<int>(FailureKind::kOther)], 50.0 / 3);
  EXPECT_EQ(FailureDetectionJson(d)["failed_kinds"]["mirrored"]["frames"], 1);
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
