// The tracker on the vendored real sequences (tests/data/real_sequences, PROVENANCE.md
// there), default config, all frames, scored after the run against the hand masks made
// by the colour rule (datasets/hand_mask_rule.h).
//
// The floors are guards, not targets: a little below what the tracker reached when they
// were set (results/real_sequences/report.md), so that a regression fails them. The
// issue's target, mask IoU >= 0.6 on 90% of the frames, is far off: the model covers the
// fingers behind the object, which the mask does not. Outside the object (the visible mask
// IoU, against the object masks of the same colour rules) it is nearer.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "eval/track_outputs.h"
#include "eval/tracker_method.h"

namespace handtrack::eval {
namespace {

TEST(RealSequencesTest, MaskIoUFloors) {
  EvalOptions options;
  options.data_dir = std::filesystem::path(HT_TEST_DATA_DIR) / "real_sequences";
  options.depth_only = true;
  options.progress = false;
  options.source_dir = HT_SOURCE_DIR;
  EvalRun run = RunEvaluation(options, {TrackerMethod(TrackerConfig{})});
  ScoreHandMasks(options, run);
  // Floors of the median mask IoU and of the share of frames with mask IoU >= 0.3, 0.05
  // below what was reached when set: bar_red 0.424 and 97.1%, cube_white 0.290 and 43.4%
  // (with recovery.max_col: 0.418 and 97.1%, 0.295 and 47.2%).
  // (No frame reaches 0.6 yet, so a floor on that share would guard nothing.)
  const std::map<std::string, std::pair<double, double>> floors = {{"bar_red", {0.37, 0.92}},
                                                                   {"cube_white", {0.24, 0.38}}};
  const std::map<std::string, std::pair<double, double>> visible_floors = {
      {"bar_red", {0.53, 0.30}}, {"cube_white", {0.41, 0.01}}};
  ASSERT_EQ(run.methods.front().sequences.size(), floors.size());
  for (const SequenceRun& s : run.methods.front().sequences) {
    const TrackSummary t = SummariseTrack(s);
    ASSERT_TRUE(t.mask_iou) << s.name;
    EXPECT_EQ(t.mask_iou->frames, t.frames) << s.name;
    EXPECT_GE(t.mask_iou->median, floors.at(s.name).first) << s.name;
    const double fair =
        std::count_if(s.mask_iou.begin(), s.mask_iou.end(),
                      [](const std::optional<double>& v) { return v && *v >= 0.3; });
    EXPECT_GE(fair / t.frames, floors.at(s.name).second) << s.name;
    // Outside the object: floors 0.05 below the medians reached when set (bar_red 0.589,
    // cube_white 0.477), and of the share >= 0.6 (41.8% and 8.7%) 5 points below. Re-set
    // with the convergence rule (optimizer.max_iterations 30, 0.85 mm better on synthdev):
    // medians 0.578 and 0.456, shares 35.3% and 6.4%.
    ASSERT_TRUE(t.visible_mask_iou) << s.name;
    EXPECT_EQ(t.visible_mask_iou->frames, t.frames) << s.name;
    EXPECT_GE(t.visible_mask_iou->median, visible_floors.at(s.name).first) << s.name;
    EXPECT_GE(t.visible_mask_iou->good_fraction, visible_floors.at(s.name).second) << s.name;
  }
}

}  // namespace
}  // namespace handtrack::eval
