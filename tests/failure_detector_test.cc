// The failure detector's triggers (failure_detector.h), each on its own.
#include "tracker/failure_detector.h"

#include <gtest/gtest.h>

namespace handtrack {
namespace {

RecoveryOptions Triggers() {
  RecoveryOptions o;
  o.sim_ratio = 0.6, o.iou_drop = 0.04, o.min_iou = 0.5, o.max_col = 0.005, o.window = 5;
  return o;
}

// Frames with E_sim 0.5 and IoU 0.8 remembered.
FailureDetector Steady(int frames, const RecoveryOptions& o = Triggers()) {
  FailureDetector d(o);
  for (int i = 0; i < frames; ++i) d.Remember(0.5, 0.8);
  return d;
}

TEST(FailureDetectorTest, ASteadyFrameIsNotLost) {
  EXPECT_EQ(0, Steady(10).Alarms(0.5, 0.0, 0.8));
  EXPECT_EQ(0, Steady(10).Alarms(0.31, 0.004, 0.77));  // just inside every trigger
}

TEST(FailureDetectorTest, SimilarityFallsBelowItsMedian) {
  EXPECT_NE(0, Steady(10).Alarms(0.29, 0.0, 0.8));  // 0.29 < 0.6 x 0.5
}

TEST(FailureDetectorTest, IoUDropsBelowItsMedian) {
  EXPECT_NE(0, Steady(10).Alarms(0.5, 0.0, 0.75));  // 0.75 < 0.8 - 0.04
}

TEST(FailureDetectorTest, IoUBelowTheFloorWithoutHistory) {
  FailureDetector none(Triggers());
  EXPECT_NE(0, none.Alarms(0.5, 0.0, 0.45));
  EXPECT_EQ(0, none.Alarms(0.01, 0.0, 0.55)) << "the medians need three frames";
}

TEST(FailureDetectorTest, OwnFingersInEachOther) {
  EXPECT_NE(0, Steady(0).Alarms(0.5, 0.006, 0.8));
  RecoveryOptions off = Triggers();
  off.max_col = 0;
  EXPECT_EQ(0, Steady(0, off).Alarms(0.5, 1.0, 0.8));
}

TEST(FailureDetectorTest, SaysWhichTriggersFired) {
  EXPECT_EQ(Steady(10).Alarms(0.5, 0.0, 0.8), 0);
  EXPECT_EQ(Steady(10).Alarms(0.29, 0.0, 0.8), kAlarmSim);
  EXPECT_EQ(Steady(10).Alarms(0.5, 0.0, 0.75), kAlarmIouDrop);
  EXPECT_EQ(Steady(10).Alarms(0.5, 0.006, 0.8), kAlarmCol);
  // 0.45: below the floor and 0.35 below the median.
  EXPECT_EQ(Steady(10).Alarms(0.29, 0.006, 0.45),
            kAlarmMinIou | kAlarmCol | kAlarmSim | kAlarmIouDrop);
  EXPECT_EQ(FailureDetector(Triggers()).Alarms(0.01, 0.0, 0.45), kAlarmMinIou)
      << "without history only the floor and E_col";
  EXPECT_EQ(AlarmNames(0), "");
  EXPECT_EQ(AlarmNames(kAlarmIouDrop), "iou_drop");
  EXPECT_EQ(AlarmNames(kAlarmSim | kAlarmMinIou), "min_iou+sim");
  EXPECT_EQ(AlarmNames(kAlarmMinIou | kAlarmCol | kAlarmSim | kAlarmIouDrop),
            "min_iou+col+sim+iou_drop");
}

TEST(FailureDetectorTest, TheMediansAreOfTheLastWindowOfFrames) {
  FailureDetector d = Steady(10);
  // Five frames (the window) at a lower IoU: the old ones are forgotten.
  for (int i = 0; i < 5; ++i) d.Remember(0.5, 0.6);
  EXPECT_EQ(0, d.Alarms(0.5, 0.0, 0.58));
  d.Clear();
  EXPECT_EQ(0, d.Alarms(0.01, 0.0, 0.55)) << "cleared: no history";
}

}  // namespace
}  // namespace handtrack
