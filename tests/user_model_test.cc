// The user-specific fit against hands of known size: the start of each synthdev sequence
// (its subject and motion; the generator's surface, not a sum of Gaussians),
// rendered without noise, tracked from the rest-pose hypotheses as any first frame is; the
// fitted model's measurements (hand_measurements.h) against the subject's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "datasets/synth/procedural_motion.h"
#include "datasets/synth/surface_renderer.h"
#include "datasets/synth/synth_dev.h"
#include "tracker/hand_measurements.h"
#include "tracker/tracker.h"

namespace handtrack {
namespace {

using datasets::SubjectMeasurements;

struct Fitted {
  SubjectMeasurements truth;
  HandMeasurements model;
};

// synthdev's subjects 1..6, each at the start of its own sequence's motion (SynthDevHand at
// seed 1, two frames of it), fitted with `config`.
std::vector<Fitted> FitSynthdevSubjects(const TrackerConfig& config) {
  const CameraIntrinsics camera = Senz3dIntrinsics();
  std::vector<Fitted> out;
  for (size_t i = 0; i < datasets::MotionThemes().size(); ++i) {
    const datasets::SyntheticHand hand = datasets::SynthDevHand(i, 1, 2, HandSide::kRight);
    const datasets::SubjectHand& subject = hand.subject;
    const datasets::SubjectPose& first = hand.poses.front();
    const DepthImage depth = datasets::RenderDepth(
        datasets::SubjectScene(subject, datasets::PoseSubjectHand(subject, first), {0, 0, 1}, 850),
        camera);
    Tracker tracker(camera, config);
    tracker.Step(depth);
    out.push_back({subject.measurements, MeasureHandModel(MakeHandModel(tracker.scales()))});
  }
  return out;
}

double ErrorPct(double model, double truth) { return 100 * (model - truth) / truth; }

// The default model at rest: wrist to the middle finger's base 90 mm and on to its tip
// centre 90 more, its tip sphere 7.5 mm; each scale moves what it says and nothing else.
TEST(HandMeasurements, OfTheDefaultModelAndItsScales) {
  const HandMeasurements m = MeasureHandModel(MakeHandModel());
  EXPECT_NEAR(m.palm_length_mm, std::hypot(7.0, 90.0), 1e-9);
  EXPECT_NEAR(m.hand_length_mm, std::hypot(7.0, 180.0) + 7.5, 1e-9);
  EXPECT_NEAR(m.palm_width_mm, 26 + 28 + 2 * 11.0, 1e-9);
  EXPECT_NEAR(m.finger_thickness_mm, 18, 1e-9);
  const HandMeasurements fingers =
      MeasureHandModel(MakeHandModel(1, 1, 1, 1, HandSide::kRight, 1.2));
  EXPECT_EQ(fingers.palm_length_mm, m.palm_length_mm);
  EXPECT_EQ(fingers.palm_width_mm, m.palm_width_mm);
  EXPECT_NEAR(fingers.hand_length_mm, std::hypot(7.0, 90 + 1.2 * 90) + 7.5, 1e-9);
  const HandMeasurements wide = MeasureHandModel(MakeHandModel(1, 1.1, 1, 1.2, HandSide::kLeft));
  EXPECT_NEAR(wide.palm_width_mm, 1.1 * (26 + 28) + 1.2 * 22, 1e-9);
  EXPECT_NEAR(wide.finger_thickness_mm, 1.2 * 18, 1e-9);
}

// The default fit (four scales, compared by silhouette IoU) finds each subject's hand length
// and palm width within 10% (each) and 5% (their mean absolute error); when this test was
// written it reached at worst 6.9% and 9.0%, in the mean 3.5% and 2.8% (it prints them).
// The palm's length is not asserted: a silhouette does not show where the fingers begin,
// and the fit makes the palm 8% short on synthdev (report.md's "User model against the
// subject"). The default model, unfitted, misses subject 2's hand length (157 mm) by 20% and
// subject 5's palm width by 15%: the test can fail.
TEST(UserModelFit, FindsTheHandLengthAndPalmWidthOfSynthdevSubjects) {
  constexpr double kEachPct = 10, kMeanPct = 5;
  auto check = [&](const TrackerConfig& config) {
    double worst = 0, length_sum = 0, width_sum = 0;
    const std::vector<Fitted> fits = FitSynthdevSubjects(config);
    for (size_t i = 0; i < fits.size(); ++i) {
      const Fitted& f = fits[i];
      const double length = ErrorPct(f.model.hand_length_mm, f.truth.hand_length_mm);
      const double width = ErrorPct(f.model.palm_width_mm, f.truth.palm_width_mm);
      std::printf(
          "subject %zu: hand length %.0f / %.0f mm (%+.1f%%), palm width %.0f / %.0f mm "
          "(%+.1f%%), palm length %.0f / %.0f mm\n",
          i + 1, f.truth.hand_length_mm, f.model.hand_length_mm, length, f.truth.palm_width_mm,
          f.model.palm_width_mm, width, f.truth.palm_length_mm, f.model.palm_length_mm);
      worst = std::max({worst, std::abs(length), std::abs(width)});
      length_sum += std::abs(length), width_sum += std::abs(width);
    }
    const double n = static_cast<double>(fits.size());
    return std::array<double, 3>{worst, length_sum / n, width_sum / n};
  };
  const auto [worst, length, width] = check(TrackerConfig{});
  EXPECT_LT(worst, kEachPct);
  EXPECT_LT(length, kMeanPct);
  EXPECT_LT(width, kMeanPct);
  TrackerConfig unfitted;
  unfitted.user_fit.enabled = false;
  EXPECT_GT(check(unfitted)[0], kEachPct);
}

}  // namespace
}  // namespace handtrack
