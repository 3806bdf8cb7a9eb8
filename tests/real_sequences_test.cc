// The tracker on the vendored real sequences (tests/data/real_sequences, PROVENANCE.md
// there), default config, all frames, scored after the run against the hand masks made
// by the colour rule (datasets/hand_mask_rule.h).
//
// The floors are guards, not targets: a little below what the tracker reached when they
// were set (over five runs, below), so that a regression fails them. The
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

// The figures a run reaches on real data are chaotic: moving every quadtree leaf's depth
// by at most 0.01 mm (preprocess.jitter_mm, far below the sensor's noise) moved bar_red's
// share of frames with visible mask IoU >= 0.6 between 6% and 33% (and between 6% and 39%
// before L-BFGS). A floor on one run would fail with a change that does nothing, or guard
// nothing. So the floors are of the mean over the plain run and four jittered ones.
TEST(RealSequencesTest, MaskIoUFloors) {
  EvalOptions options;
  options.data_dir = std::filesystem::path(HT_TEST_DATA_DIR) / "real_sequences";
  options.depth_only = true;
  options.progress = false;
  options.source_dir = HT_SOURCE_DIR;
  struct Figures {
    double mask_median = 0, mask_fair = 0, visible_median = 0, visible_good = 0;
  };
  std::map<std::string, Figures> mean;
  constexpr int kRuns = 5;  // jitter seed 0: the plain run
  for (int seed = 0; seed < kRuns; ++seed) {
    TrackerConfig config;
    config.preprocess.jitter_mm = seed > 0 ? 0.01 : 0;
    config.preprocess.jitter_seed = std::max(seed, 1);
    EvalRun run = RunEvaluation(options, {TrackerMethod(config)});
    ScoreHandMasks(options, run);
    ASSERT_EQ(run.methods.front().sequences.size(), 2u);
    for (const SequenceRun& s : run.methods.front().sequences) {
      const TrackSummary t = SummariseTrack(s);
      ASSERT_TRUE(t.mask_iou && t.visible_mask_iou) << s.name;
      EXPECT_EQ(t.mask_iou->frames, t.frames) << s.name;
      EXPECT_EQ(t.visible_mask_iou->frames, t.frames) << s.name;
      const double fair =
          std::count_if(s.mask_iou.begin(), s.mask_iou.end(),
                        [](const std::optional<double>& v) { return v && *v >= 0.3; });
      Figures& m = mean[s.name];
      m.mask_median += t.mask_iou->median / kRuns;
      m.mask_fair += fair / t.frames / kRuns;
      m.visible_median += t.visible_mask_iou->median / kRuns;
      m.visible_good += t.visible_mask_iou->good_fraction / kRuns;
    }
  }
  // Floors of the means, 0.04 below the medians' and 5 points below the shares' when set:
  // bar_red's, set with the tracked frames' 8 px quadtree roots, mask IoU median 0.412,
  // share >= 0.3 96.3%, visible median 0.585, share >= 0.6 41.1%; cube_white's, set with
  // L-BFGS tracked frames before, 0.288, 44.5%, 0.464, 8.0% (with the 8 px roots 0.279,
  // 41.2%, 0.478, 10.1%). (No frame's mask IoU reaches 0.6 yet, so a floor on that share
  // would guard nothing. Outside the object, the visible mask IoU, it is nearer.)
  const std::map<std::string, Figures> floors = {{"bar_red", {0.37, 0.91, 0.54, 0.36}},
                                                 {"cube_white", {0.25, 0.39, 0.42, 0.03}}};
  for (const auto& [name, f] : floors) {
    ASSERT_TRUE(mean.count(name)) << name;
    const Figures& m = mean.at(name);
    EXPECT_GE(m.mask_median, f.mask_median) << name;
    EXPECT_GE(m.mask_fair, f.mask_fair) << name;
    EXPECT_GE(m.visible_median, f.visible_median) << name;
    EXPECT_GE(m.visible_good, f.visible_good) << name;
  }
}

}  // namespace
}  // namespace handtrack::eval
