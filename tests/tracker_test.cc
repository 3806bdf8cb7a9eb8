// The tracker pipeline: preprocessing, config, determinism, bad frames, tracking a known
// motion.
#include "tracker/tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "test_scenes.h"
#include "tracker/largest_component.h"
#include "tracker/silhouette.h"

namespace handtrack {
namespace {

using testing_scenes::OpenHandAt;
using testing_scenes::PaintModel;

TEST(Preprocess, FlatPlaneGivesRootCellsWithTheirDepth) {
  DepthImage depth(64, 32);
  std::fill(depth.depth_mm.begin(), depth.depth_mm.end(), 400.f);
  PreprocessOptions options;
  options.max_leaf_px = 16;  // 16 px root cells
  const ImageMixture m =
      BuildImageMixture(FilterDepth(depth, options), Senz3dIntrinsics(), options);
  ASSERT_EQ(m.gaussians.size(), 8u);
  for (const ImageGaussian& g : m.gaussians) {
    EXPECT_DOUBLE_EQ(g.sigma_px, 16 / std::numbers::sqrt2);
    EXPECT_DOUBLE_EQ(g.depth_mm, 400);
  }
  EXPECT_DOUBLE_EQ(m.gaussians[0].u_px, 7.5);
  EXPECT_DOUBLE_EQ(m.gaussians[0].v_px, 7.5);
}

TEST(Preprocess, DepthStepSplitsTheCellAndRangeCutDropsFarPixels) {
  DepthImage depth(16, 16);
  for (int v = 0; v < 16; ++v)
    for (int u = 0; u < 16; ++u) depth.at(u, v) = u < 8 ? 300.f : 340.f;  // 40 mm step
  PreprocessOptions options;
  options.median_size = 1;
  options.max_leaf_px = 16;
  ImageMixture m = BuildImageMixture(FilterDepth(depth, options), Senz3dIntrinsics(), options);
  ASSERT_EQ(m.gaussians.size(), 4u);  // split once into 8 px cells, each flat
  for (const ImageGaussian& g : m.gaussians) EXPECT_DOUBLE_EQ(g.depth_mm, g.u_px < 8 ? 300 : 340);
  options.far_mm = 320;  // the far half is cut away
  m = BuildImageMixture(FilterDepth(depth, options), Senz3dIntrinsics(), options);
  ASSERT_EQ(m.gaussians.size(), 1u);  // one 16 px leaf over the valid half
  EXPECT_DOUBLE_EQ(m.gaussians[0].depth_mm, 300);
}

TEST(Preprocess, PartInBoxKeepsTheGaussiansInsideWithTheWholesOrItsOwnNormaliser) {
  DepthImage depth(64, 32);
  std::fill(depth.depth_mm.begin(), depth.depth_mm.end(), 400.f);
  for (int v = 0; v < 32; ++v)
    for (int u = 32; u < 64; ++u) depth.at(u, v) = 450.f;  // the right half further away
  PreprocessOptions options;
  options.max_leaf_px = 16;
  const ImageMixture all =
      BuildImageMixture(FilterDepth(depth, options), Senz3dIntrinsics(), options);
  ASSERT_EQ(all.gaussians.size(), 8u);  // 16 px root cells centred at u = 7.5, 23.5, ...
  const ImageMixture right = PartInBox(all, PixelBox{33, 0, 63, 31}, PartNormaliser::kWhole);
  ASSERT_EQ(right.gaussians.size(), 4u);
  EXPECT_EQ(right.self_overlap, all.self_overlap);
  // With its own normaliser: that of a mixture of its Gaussians alone.
  const ImageMixture own = PartInBox(all, PixelBox{33, 0, 63, 31}, PartNormaliser::kOwn);
  EXPECT_DOUBLE_EQ(own.self_overlap, MakeImageMixture(right.gaussians).self_overlap);
  EXPECT_LT(own.self_overlap, 0.75 * all.self_overlap);
  for (Eigen::Index i = 0; i < right.depth_mm.size(); ++i) {
    EXPECT_EQ(right.depth_mm[i], 450);
    EXPECT_GT(right.u_px[i], 33);
    EXPECT_EQ(right.u_px[i], right.gaussians[i].u_px);
  }
  // Its depth index finds its own Gaussians: none below 450 mm, all up to it.
  EXPECT_EQ(CountDepthBelow<true>(right, 450), 0);
  EXPECT_EQ(CountDepthBelow<false>(right, 450), 4);
  // A box over the whole image keeps everything, bit for bit.
  const ImageMixture whole = PartInBox(all, PixelBox{0, 0, 63, 31}, PartNormaliser::kWhole);
  EXPECT_EQ(whole.self_overlap, all.self_overlap);
  EXPECT_TRUE((whole.u_px == all.u_px).all() && (whole.depth_mm == all.depth_mm).all());
  EXPECT_EQ(whole.depth_bin_start, all.depth_bin_start);
  EXPECT_TRUE(PartInBox(all, PixelBox{}, PartNormaliser::kWhole).gaussians.empty());
}

TEST(Preprocess, ValidPixelBoxBoundsTheValidPixels) {
  DepthImage depth(40, 30);
  EXPECT_TRUE(ValidPixelBox(depth).empty());
  depth.at(7, 20) = 300.f, depth.at(31, 4) = 1e-30f;  // the tiniest positive value counts
  const PixelBox box = ValidPixelBox(depth);
  EXPECT_EQ(box.u0, 7);
  EXPECT_EQ(box.v0, 4);
  EXPECT_EQ(box.u1, 31);
  EXPECT_EQ(box.v1, 20);
}

TEST(PixelBox, UnitedHoldsBothAndIgnoresAnEmptyOne) {
  const PixelBox a{2, 3, 10, 12}, b{8, 1, 20, 5};
  const PixelBox both = a.United(b);
  EXPECT_EQ(both.u0, 2);
  EXPECT_EQ(both.v0, 1);
  EXPECT_EQ(both.u1, 20);
  EXPECT_EQ(both.v1, 12);
  const PixelBox same = PixelBox{}.United(a);
  EXPECT_EQ(same.u0, 2);
  EXPECT_EQ(same.v1, 12);
  EXPECT_EQ(a.United(PixelBox{}).u1, 10);
  EXPECT_TRUE(PixelBox{}.United(PixelBox{}).empty());
}

TEST(PixelBox, MaskBoxAndGrownClipToTheImage) {
  std::vector<uint8_t> mask(10 * 8, 0);
  EXPECT_TRUE(MaskBox(mask, 10).empty());
  EXPECT_TRUE(MaskBox(mask, 10).Grown(1.0, 10, 8).empty());
  mask[3 * 10 + 4] = mask[5 * 10 + 7] = 1;  // (u, v) = (4, 3) and (7, 5)
  const PixelBox box = MaskBox(mask, 10);
  EXPECT_EQ(std::vector<int>({box.u0, box.v0, box.u1, box.v1}), std::vector<int>({4, 3, 7, 5}));
  const PixelBox grown = box.Grown(1.0, 10, 8);  // by 3 px across, 2 px down, clipped
  EXPECT_EQ(std::vector<int>({grown.u0, grown.v0, grown.u1, grown.v1}),
            std::vector<int>({1, 1, 9, 7}));
  const PixelBox half = box.Grown(0.5, 10, 8);  // floor(1.5) = 1, floor(1) = 1
  EXPECT_EQ(std::vector<int>({half.u0, half.v0, half.u1, half.v1}), std::vector<int>({3, 2, 8, 6}));
  EXPECT_TRUE(box.Contains(4, 3) && box.Contains(7, 5) && !box.Contains(3.9, 4));
}

TEST(Preprocess, MedianRemovesAnIsolatedFlyingPixel) {
  DepthImage depth(9, 9);
  std::fill(depth.depth_mm.begin(), depth.depth_mm.end(), 300.f);
  depth.at(4, 4) = 450.f;
  const DepthImage filtered = FilterDepth(depth, PreprocessOptions{});
  EXPECT_FLOAT_EQ(filtered.at(4, 4), 300.f);
}

// The filter against the definition: the median of the valid pixels of each window
// (nth_element), kept only when most of the window is valid; random depths with a fifth
// of the pixels invalid, so that every count of valid pixels occurs.
// preprocess.jitter_mm: each leaf's depth moves by at most that much, a fixed pattern of
// the seed; the leaves stay the same cells.
TEST(Preprocess, JitterMovesEachLeafsDepthByAtMostItsAmplitude) {
  DepthImage depth(64, 48);
  for (int v = 0; v < 48; ++v)
    for (int u = 0; u < 64; ++u) depth.at(u, v) = static_cast<float>(300 + (u / 8) * 7);
  PreprocessOptions o;
  const ImageMixture plain = BuildImageMixture(FilterDepth(depth, o), Senz3dIntrinsics(), o);
  o.jitter_mm = 0.01, o.jitter_seed = 3;
  const ImageMixture a = BuildImageMixture(FilterDepth(depth, o), Senz3dIntrinsics(), o);
  const ImageMixture again = BuildImageMixture(FilterDepth(depth, o), Senz3dIntrinsics(), o);
  o.jitter_seed = 4;
  const ImageMixture b = BuildImageMixture(FilterDepth(depth, o), Senz3dIntrinsics(), o);
  ASSERT_EQ(a.gaussians.size(), plain.gaussians.size());
  ASSERT_GT(a.gaussians.size(), 4u);
  EXPECT_TRUE((a.depth_mm == again.depth_mm).all());
  EXPECT_FALSE((a.depth_mm == b.depth_mm).all());
  EXPECT_FALSE((a.depth_mm == plain.depth_mm).all());
  // The same cells, each within the amplitude.
  for (const ImageGaussian& g : a.gaussians) {
    const auto same = std::find_if(plain.gaussians.begin(), plain.gaussians.end(), [&](auto& p) {
      return p.u_px == g.u_px && p.v_px == g.v_px && p.sigma_px == g.sigma_px;
    });
    ASSERT_NE(same, plain.gaussians.end()) << g.u_px << ", " << g.v_px;
    EXPECT_NEAR(g.depth_mm, same->depth_mm, 0.01);
  }
}

TEST(Preprocess, MedianMatchesThePlainDefinition) {
  for (const int size : {3, 5}) {
    DepthImage depth(41, 29);
    uint64_t state = 12345;
    for (float& d : depth.depth_mm) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const uint32_t x = static_cast<uint32_t>(state >> 33);
      d = x % 5 == 0 ? 0.f : 200.f + static_cast<float>(x % 300);
    }
    PreprocessOptions options;
    options.median_size = size;
    const DepthImage filtered = FilterDepth(depth, options);
    const int r = size / 2;
    for (int v = 0; v < depth.height; ++v) {
      for (int u = 0; u < depth.width; ++u) {
        std::vector<float> values;
        for (int dv = -r; dv <= r; ++dv)
          for (int du = -r; du <= r; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu >= 0 && vv >= 0 && uu < depth.width && vv < depth.height && depth.at(uu, vv) > 0)
              values.push_back(depth.at(uu, vv));
          }
        float expected = 0;
        if (2 * static_cast<int>(values.size()) > size * size) {
          std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
          expected = values[values.size() / 2];
        }
        ASSERT_EQ(filtered.at(u, v), expected) << "size " << size << " at " << u << ", " << v;
      }
    }
  }
}

TEST(TrackerConfig, KeysParseAndChecksReject) {
  TrackerConfig c;
  EXPECT_TRUE(SetConfigField(c, "weights.col", "0.5"));
  EXPECT_DOUBLE_EQ(c.objective.term("col").weight, 0.5);
  EXPECT_TRUE(SetConfigField(c, "iterations", "12"));
  EXPECT_EQ(c.optimizer.iterations, 12);
  EXPECT_TRUE(SetConfigField(c, "terms.dan", "false"));
  EXPECT_FALSE(c.objective.term("dan").on);
  EXPECT_FALSE(SetConfigField(c, "weights.nope", "1"));
  EXPECT_THROW(SetConfigField(c, "iterations", "ten"), std::invalid_argument);
  EXPECT_THROW(SetConfigField(c, "alpha", "0.5x"), std::invalid_argument);
  EXPECT_FALSE(c.Check().has_value());
  c.optimizer.alpha = 2;
  ASSERT_TRUE(c.Check().has_value());
  EXPECT_NE(c.Check()->find("alpha"), std::string::npos);
  EXPECT_THROW(Tracker(Senz3dIntrinsics(), c), std::invalid_argument);
}

// Each options struct checks itself; what relates two structs is the whole config's.
TEST(TrackerConfig, EachOptionsStructChecksItself) {
  EXPECT_FALSE(HandsOptions{}.Check() || PreprocessOptions{}.Check() ||
               ObjectiveOptions{}.Check() || OptimizerOptions{}.Check() ||
               UserFitOptions{}.Check() || RecoveryOptions{}.Check());
  RecoveryOptions r;
  r.window = 2;
  EXPECT_NE(r.Check().value_or("").find("recovery.window"), std::string::npos);
  OptimizerOptions o;
  o.step_shrink = 1;
  EXPECT_NE(o.Check().value_or("").find("step.shrink"), std::string::npos);
  // recovery.min_leaf_px 8 is fine on its own, not below quadtree.min_leaf_px 16.
  TrackerConfig c;
  c.preprocess.max_leaf_px = 32;
  c.preprocess.min_leaf_px = 16;
  EXPECT_FALSE(c.recovery.Check().has_value());
  EXPECT_NE(c.Check().value_or("").find("recovery.min_leaf_px"), std::string::npos);
}

// Each bad value is named by its own key, and infinities do not pass as "large".
TEST(TrackerConfig, ChecksNameTheBadKeyAndRejectInfinities) {
  const double inf = std::numeric_limits<double>::infinity();
  auto message = [](const TrackerConfig& c) { return c.Check().value_or("(passes)"); };
  TrackerConfig c;
  c.user_fit.min_scale = 0;
  EXPECT_NE(message(c).find("user_fit.min_scale"), std::string::npos) << message(c);
  c = {}, c.user_fit.max_scale = 0.5;
  EXPECT_NE(message(c).find("user_fit.max_scale"), std::string::npos) << message(c);
  c = {}, c.optimizer.step_grow = inf;
  EXPECT_NE(message(c).find("step.grow"), std::string::npos) << message(c);
  c = {}, c.objective.smo_translation_per_mm = inf;
  EXPECT_NE(message(c).find("smoothness.translation_per_mm"), std::string::npos) << message(c);
  c = {}, c.objective.dan_far_mm = inf;
  EXPECT_NE(message(c).find("dangling.far_mm"), std::string::npos) << message(c);
  c = {}, c.objective.tip_candidates = 0;
  EXPECT_NE(message(c).find("tip.candidates"), std::string::npos) << message(c);
  c = {}, c.objective.tip_min_geodesic_mm = -1;
  EXPECT_NE(message(c).find("tip.min_geodesic_mm"), std::string::npos) << message(c);
  c = {}, c.objective.tip_explained_mm = inf;
  EXPECT_NE(message(c).find("tip.explained_mm"), std::string::npos) << message(c);
  c = {}, c.objective.tip_reach_mm = 0;
  EXPECT_NE(message(c).find("tip.reach_mm"), std::string::npos) << message(c);
  c = {}, c.preprocess.quadtree_c_mm = inf;
  EXPECT_NE(message(c).find("quadtree.c_mm"), std::string::npos) << message(c);
  c = {}, c.preprocess.first_frame_max_leaf_px = 12;
  EXPECT_NE(message(c).find("quadtree.first_frame_max_leaf_px"), std::string::npos) << message(c);
  c = {}, c.preprocess.first_frame_max_leaf_px = 0;  // the tracked frames' root cells
  EXPECT_EQ(message(c), "(passes)");
  c = {}, c.user_fit.frames = 0;
  EXPECT_NE(message(c).find("user_fit.frames"), std::string::npos) << message(c);
  c = {};
  EXPECT_TRUE(SetConfigField(c, "hands.side", "left"));
  EXPECT_EQ(c.hands.side, "left");
  EXPECT_EQ(message(c), "(passes)");
  c.hands.side = "both";
  EXPECT_NE(message(c).find("hands.side = both: must be right, left or auto"), std::string::npos)
      << message(c);
  c = {}, c.hands.side_frames = 0;
  EXPECT_NE(message(c).find("hands.side_frames"), std::string::npos) << message(c);
  // Keeping the largest surface keeps one of two hands.
  c = {}, c.preprocess.component_step_mm = 10;
  EXPECT_EQ(message(c), "(passes)");
  c.hands.count = 2;
  EXPECT_NE(
      message(c).find("preprocess.component_step_mm = 10: must be 0 (off) with hands.count = 2"),
      std::string::npos)
      << message(c);
}

// hands.side = auto's rule: the relative gains of the left model in E_sim and in the IoU,
// summed. Cases like those of the development data (tracker.cc).
TEST(SideDecision, TheLeftWinsOnItsSummedRelativeGains) {
  auto left = [](double sim_right, double sim_left, double iou_right, double iou_left) {
    SideDecision d;
    d.frames = 30, d.sim_sum = {sim_right, sim_left}, d.iou_sum = {iou_right, iou_left};
    return LeftWins(d);
  };
  EXPECT_TRUE(left(13.5, 14.4, 18.8, 21.4));   // both measures choose the left
  EXPECT_FALSE(left(17.1, 15.0, 23.0, 19.5));  // both the right
  EXPECT_TRUE(left(16.9, 16.6, 19.5, 21.0));   // E_sim the right by 2%, the IoU the left by 7%
  EXPECT_FALSE(left(17.4, 17.1, 18.5, 18.7));  // E_sim the right by 2%, the IoU the left by 1%
  EXPECT_FALSE(left(-1.0, -1.2, 15.0, 15.1));  // E_sim below 0: by its magnitude
  EXPECT_FALSE(left(0, 0, 0, 0));              // nothing compared: the right
}

class TrackerTest : public testing::Test {
 protected:
  // A hand of the default model moving sideways and turning, 12 frames.
  void SetUp() override {
    camera_ = Senz3dIntrinsics();
    const HandModel model = MakeHandModel();
    for (int f = 0; f < 12; ++f) {
      HandPose theta = OpenHandAt(-10 + 2.0 * f, 70, 340);
      theta[5] = 0.02 * f;
      theta[FingerParam(kIndex, 1)] = 0.2 + 0.04 * f;
      truth_.push_back(theta);
      frames_.push_back(PaintModel(model, theta, camera_));
      tips_.push_back(ModelFingertips(model, ForwardKinematics(model.shape, theta)));
    }
    config_.user_fit.enabled = false;  // the truth is the default model
    config_.hands.side = "right";      // ... a right hand (TellsALeftHand... tests auto)
  }

  // Tracks `frames` with `config`: the last frame's diagnostics and its mean fingertip
  // error (mm) against `tips`' last.
  std::pair<FrameDiagnostics, double> LastFrame(
      const std::vector<DepthImage>& frames,
      const std::vector<std::array<Eigen::Vector3d, kNumFingers>>& tips,
      const TrackerConfig& config) const {
    Tracker tracker(camera_, config);
    FrameOutput out;
    for (const DepthImage& frame : frames) out = tracker.Step(frame);
    double e = 0;
    for (int i = 0; i < kNumFingers; ++i)
      e += (out.fingertips_in_camera[i] - tips.back()[i]).norm() / kNumFingers;
    return {out.diagnostics, e};
  }

  CameraIntrinsics camera_;
  TrackerConfig config_;
  std::vector<HandPose> truth_;
  std::vector<DepthImage> frames_;
  std::vector<std::array<Eigen::Vector3d, kNumFingers>> tips_;
};

TEST_F(TrackerTest, FollowsAKnownMotion) {
  const TrackResult r = Track(frames_, camera_, config_);
  ASSERT_EQ(r.frames.size(), frames_.size());
  for (size_t f = 0; f < frames_.size(); ++f) {
    double err = 0;
    for (int i = 0; i < kNumFingers; ++i)
      err += (r.frames[f].fingertips_in_camera[i] - tips_[f][i]).norm() / kNumFingers;
    EXPECT_LT(err, 15.0) << "frame " << f;
    EXPECT_GT(r.frames[f].diagnostics.image_gaussians, 10);
    EXPECT_FALSE(r.frames[f].diagnostics.lost);
  }
}

// Started from a deliberately wrong first pose (turned by 1.5 rad in the image plane,
// 40 mm aside), the tracker notices from its own signals and re-initialises within a few
// frames; with recovery off it stays lost.
TEST_F(TrackerTest, RecoversFromAWrongFirstPose) {
  HandPose wrong = truth_[0];
  wrong[5] += 1.8, wrong[0] += 40;  // turned about 100 degrees in the image
  auto errors = [&](bool recovery) {
    TrackerConfig config = config_;
    config.recovery.enabled = recovery;
    Tracker tracker(camera_, config);
    tracker.SetInitialPose(wrong);
    std::vector<double> err;
    for (size_t f = 0; f < frames_.size(); ++f) {
      const FrameOutput out = tracker.Step(frames_[f]);
      double e = 0;
      for (int i = 0; i < kNumFingers; ++i)
        e += (out.fingertips_in_camera[i] - tips_[f][i]).norm() / kNumFingers;
      err.push_back(e);
    }
    return err;
  };
  const std::vector<double> with = errors(true), without = errors(false);
  EXPECT_GT(with[0], 100.0);  // the start really is wrong
  for (size_t f = 3; f < with.size(); ++f) EXPECT_LT(with[f], 25.0) << "frame " << f;
  EXPECT_GT(without.back(), 100.0);
  // The same with recovery.finger_shift_mm's two more candidates.
  config_.recovery.finger_shift_mm = 18;
  const std::vector<double> shifted = errors(true);
  for (size_t f = 3; f < shifted.size(); ++f) EXPECT_LT(shifted[f], 25.0) << "frame " << f;
  // And with the candidates racing: only the best after 2 iterations go on.
  config_.recovery.finger_shift_mm = 0;
  for (const int keep : {1, 2}) {
    config_.recovery.race_iterations = 2, config_.recovery.race_keep = keep;
    const std::vector<double> raced = errors(true);
    for (size_t f = 3; f < raced.size(); ++f)
      EXPECT_LT(raced[f], 25.0) << "race_keep " << keep << ", frame " << f;
  }
}

// user_fit.refit_if_never_tracked: started from a wrong pose, the first fit is made
// there; the first re-initialisation, before any frame looked tracked, fits again. A
// track that is right from the first frame never does.
TEST_F(TrackerTest, AFitMadeAtAWrongFirstPoseIsRedoneAtTheReinitialisation) {
  HandPose wrong = truth_[0];
  wrong[5] += 1.8, wrong[0] += 40;
  auto run = [&](bool refit, const HandPose* start) {
    TrackerConfig config = config_;
    config.user_fit.enabled = true;
    config.user_fit.refit_if_never_tracked = refit;
    Tracker tracker(camera_, config);
    if (start) tracker.SetInitialPose(*start);
    int refits = 0, reinit_frame = -1, refit_frame = -1;
    double last_mm = 0;
    for (size_t f = 0; f < frames_.size(); ++f) {
      const FrameOutput out = tracker.Step(frames_[f]);
      const FrameDiagnostics& d = out.diagnostics;
      if (d.reinitialised && reinit_frame < 0) reinit_frame = static_cast<int>(f);
      if (d.user_model_refitted) ++refits, refit_frame = static_cast<int>(f);
      last_mm = 0;
      for (int i = 0; i < kNumFingers; ++i)
        last_mm += (out.fingertips_in_camera[i] - tips_[f][i]).norm() / kNumFingers;
    }
    return std::tuple(refits, reinit_frame, refit_frame, last_mm);
  };
  const auto [refits, reinit_frame, refit_frame, last_mm] = run(true, &wrong);
  EXPECT_EQ(refits, 1);
  EXPECT_GE(reinit_frame, 1);
  EXPECT_EQ(refit_frame, reinit_frame);
  EXPECT_LT(last_mm, 15.0);  // the track holds through the change of model
  EXPECT_EQ(std::get<0>(run(false, &wrong)), 0);
  EXPECT_EQ(std::get<0>(run(true, nullptr)), 0);  // tracked from the first frame
  // (What the refit buys is measured on synthdev's wrong_start row, tracker_config.h: on
  // these 12 frames of the default model the first fit is no worse, 7.1 mm at the end
  // against 8.4 with the refit.)
}

// recovery.last_good: a bent hand, tracked, is away for a frame and then back where it
// was. Recovery's rest-pose hypotheses are of an open hand, and the tracked pose followed
// the jump; the last pose that raised no alarm is where the hand is again (seen: 5 mm
// against 14 without it).
TEST_F(TrackerTest, RecoveryTriesTheLastPoseThatRaisedNoAlarm) {
  const HandModel model = MakeHandModel();
  std::vector<DepthImage> frames;
  std::vector<std::array<Eigen::Vector3d, kNumFingers>> tips;
  for (int f = 0; f < 7; ++f) {
    HandPose theta = truth_[f];
    for (int finger = kIndex; finger <= kLittle; ++finger) {
      theta[FingerParam(finger, 1)] = 0.9, theta[FingerParam(finger, 2)] = 1.0;
      theta[FingerParam(finger, 3)] = 0.5;
    }
    if (f == 5) theta[0] += 150, theta[5] += 0.6;  // away for a frame, then back
    frames.push_back(PaintModel(model, theta, camera_));
    tips.push_back(ModelFingertips(model, ForwardKinematics(model.shape, theta)));
  }
  auto last_frame = [&](bool last_good) {
    TrackerConfig config = config_;
    config.optimizer.max_iterations = 0, config.recovery.second_look_iterations = 0;
    config.recovery.last_good = last_good;
    config.recovery.max_col = 0;  // the bent fingers touch
    return LastFrame(frames, tips, config);
  };
  const auto [with, with_mm] = last_frame(true);
  const auto [without, without_mm] = last_frame(false);
  EXPECT_TRUE(with.reinitialised);
  EXPECT_TRUE(without.recovery_tried);
  EXPECT_LT(with_mm, 10.0);
  EXPECT_LT(with_mm, without_mm - 5.0);
  // The last good pose also wins when the candidates race as the two-hand configs' do
  // (5 iterations, the best 2 on); and, without E_tip, when one goes on after 2. (With
  // E_tip, after 2 iterations a rest pose leads and the frame ends 18.7 mm off; after 3,
  // 3.8 mm.)
  config_.recovery.race_iterations = 5, config_.recovery.race_keep = 2;
  const auto [raced, raced_mm] = last_frame(true);
  EXPECT_TRUE(raced.reinitialised);
  EXPECT_LT(raced_mm, 10.0);
  config_.recovery.race_iterations = 2, config_.recovery.race_keep = 1;
  config_.objective.term("tip").on = false;
  const auto [quick, quick_mm] = last_frame(true);
  EXPECT_TRUE(quick.reinitialised);
  EXPECT_LT(quick_mm, 10.0);
}

// A jump of the hand that a fixed 10 iterations do not catch up with makes the frame look
// lost; with recovery.second_look_iterations the same frame is iterated further and
// tracked, without trying the hypotheses. The default's convergence rule (max_iterations)
// catches it in the frame's own iterations.
TEST_F(TrackerTest, ASecondLookCatchesUpWithAJumpWithoutRecovery) {
  const HandModel model = MakeHandModel();
  std::vector<DepthImage> frames(frames_.begin(), frames_.begin() + 6);
  std::vector<std::array<Eigen::Vector3d, kNumFingers>> tips(tips_.begin(), tips_.begin() + 6);
  HandPose jumped = truth_[5];
  // 78 mm in a frame: 45 mm are caught in 10 iterations, and 56 mm are in some builds (the
  // sanitizer build rounds differently); 67-89 mm are not in any, but in 30.
  jumped[0] += 70, jumped[1] -= 35;
  frames.push_back(PaintModel(model, jumped, camera_));
  tips.push_back(ModelFingertips(model, ForwardKinematics(model.shape, jumped)));
  auto last_frame = [&](int second_look, int max_iterations = 0) {
    TrackerConfig config = config_;
    config.recovery.second_look_iterations = second_look;
    config.optimizer.max_iterations = max_iterations;
    return LastFrame(frames, tips, config);
  };
  const auto [without, without_mm] = last_frame(0);
  const auto [with, with_mm] = last_frame(20);
  EXPECT_TRUE(without.recovery_tried);  // the jump looks like a failure
  EXPECT_EQ(without.iterations, config_.optimizer.iterations);
  EXPECT_FALSE(with.recovery_tried);
  EXPECT_EQ(with.iterations, config_.optimizer.iterations + 20);
  EXPECT_LT(with_mm, 15.0) << "without the second look: " << without_mm << " mm";
  const auto [converged, converged_mm] = last_frame(0, TrackerConfig{}.optimizer.max_iterations);
  EXPECT_FALSE(converged.recovery_tried);
  EXPECT_GT(converged.iterations, config_.optimizer.iterations);
  EXPECT_LT(converged_mm, 15.0);
}

// recovery.max_col: a frame whose E_col is above it looks lost, whatever the other
// triggers say (all off here). A threshold below every tracked frame's E_col makes each
// try recovery; 0 turns the trigger off.
TEST_F(TrackerTest, SelfCollisionAboveMaxColLooksLost) {
  auto tried = [&](double max_col) {
    TrackerConfig config = config_;
    config.recovery.sim_ratio = 0, config.recovery.iou_drop = 1, config.recovery.min_iou = 0;
    config.recovery.second_look_iterations = 0;
    config.recovery.max_col = max_col;
    int n = 0;
    for (const FrameOutput& f : Track(frames_, camera_, config).frames) {
      n += f.diagnostics.recovery_tried;
      if (max_col > 0) {
        EXPECT_GT(f.diagnostics.terms.col_self, max_col);  // the fingers do touch
      }
    }
    return n;
  };
  EXPECT_EQ(tried(0), 0);
  EXPECT_EQ(tried(1e-9), static_cast<int>(frames_.size()) - 1);  // all but the first
}

// user_fit.frames > 1: the model is refitted once, over frames kept every frame_spacing
// tracked frames, and the track holds through the change of model.
TEST_F(TrackerTest, RefitsTheUserModelOverSeveralFramesOnce) {
  TrackerConfig config = config_;
  config.user_fit.enabled = true;
  // With the default's convergence rule (max_iterations 30) the refit goes to the length
  // scale's lower bound (0.8) here: the refit's shrink (user_fit.frames, off by default).
  config.optimizer.max_iterations = 0;
  config.user_fit.frames = 3, config.user_fit.frame_spacing = 3;
  Tracker tracker(camera_, config);
  int refits = 0, refit_frame = -1;
  for (size_t f = 0; f < frames_.size(); ++f) {
    const FrameOutput out = tracker.Step(frames_[f]);
    if (out.diagnostics.user_model_refitted) ++refits, refit_frame = static_cast<int>(f);
    double e = 0;
    for (int i = 0; i < kNumFingers; ++i)
      e += (out.fingertips_in_camera[i] - tips_[f][i]).norm() / kNumFingers;
    if (f >= 3) {
      EXPECT_LT(e, 25.0) << "frame " << f;
    }
  }
  EXPECT_EQ(refits, 1);
  EXPECT_GE(refit_frame, 6);  // frames 0, 3 and 6 at the earliest
  // The truth is the default model: the refit stays near it.
  EXPECT_NEAR(tracker.scales().length, 1.0, 0.15);
}

// A pose far off the hand puts its wrist where the forearm cut drops all of the hand.
// The hand is then not lost, the pose is: the tracker cuts at the wrist of the rest pose
// on the blob instead, and recovers.
TEST_F(TrackerTest, APoseFarOffTheHandDoesNotCutTheHandAway) {
  HandPose far = truth_[0];
  far[1] -= 300;  // 300 mm towards the fingers: all of the hand lies past its wrist
  Tracker tracker(camera_, config_);
  tracker.SetInitialPose(far);
  for (size_t f = 0; f < frames_.size(); ++f) {
    const FrameOutput out = tracker.Step(frames_[f]);
    EXPECT_FALSE(out.diagnostics.lost) << "frame " << f;
    double e = 0;
    for (int i = 0; i < kNumFingers; ++i)
      e += (out.fingertips_in_camera[i] - tips_[f][i]).norm() / kNumFingers;
    if (f >= 3) {
      EXPECT_LT(e, 25.0) << "frame " << f;
    }
  }
}

// hands.side = auto on a painted right and a painted left hand (the same motion, the left
// hand's model the mirror image): each is told apart on the first frames, and the left
// one tracked with the left model as well as the right one with the right model.
TEST_F(TrackerTest, TellsALeftHandFromARightOneAndTracksEach) {
  const HandModel left_model = MakeHandModel(1, 1, 1, 1, HandSide::kLeft);
  std::vector<DepthImage> left_frames;
  std::vector<std::array<Eigen::Vector3d, kNumFingers>> left_tips;
  for (const HandPose& theta : truth_) {
    left_frames.push_back(PaintModel(left_model, theta, camera_));
    left_tips.push_back(ModelFingertips(left_model, ForwardKinematics(left_model.shape, theta)));
  }
  TrackerConfig config = config_;
  config.hands.side = "auto";
  config.hands.side_frames = 4;
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    SCOPED_TRACE(HandSideName(side));
    const bool left = side == HandSide::kLeft;
    const TrackResult r = Track(left ? left_frames : frames_, camera_, config);
    ASSERT_TRUE(r.side_decision);
    EXPECT_EQ(r.side_decision->side, side);
    EXPECT_EQ(r.side_decision->frames, 4);
    EXPECT_EQ(r.scales.side, side);
    for (size_t f = 0; f < r.frames.size(); ++f) {
      EXPECT_EQ(r.frames[f].diagnostics.side_decided, f == 3) << "frame " << f;
      if (f < 4) continue;
      EXPECT_EQ(r.frames[f].side, side);
      double e = 0;
      for (int i = 0; i < kNumFingers; ++i)
        e += (r.frames[f].fingertips_in_camera[i] - (left ? left_tips : tips_)[f][i]).norm() /
             kNumFingers;
      // Measured 8-13 mm (Release), up to 18 mm in the sanitizer build (other arithmetic).
      EXPECT_LT(e, 20.0) << "frame " << f;
    }
  }
  // A fixed side is not decided, and a left hand given to the right model is tracked badly:
  // what auto avoids.
  const TrackResult wrong = Track(left_frames, camera_, config_);
  EXPECT_FALSE(wrong.side_decision);
  double e = 0;
  for (int i = 0; i < kNumFingers; ++i)
    e += (wrong.frames.back().fingertips_in_camera[i] - left_tips.back()[i]).norm() / kNumFingers;
  EXPECT_GT(e, 30.0) << "the right model on the left hand";  // measured 64 mm
}

TEST_F(TrackerTest, SameInputSameBits) {
  config_.user_fit.enabled = true;
  const TrackResult a = Track(frames_, camera_, config_);
  const TrackResult b = Track(frames_, camera_, config_);
  for (size_t f = 0; f < frames_.size(); ++f) {
    EXPECT_EQ(a.frames[f].theta, b.frames[f].theta) << "frame " << f;  // exact, not near
  }
  EXPECT_EQ(a.scales.length, b.scales.length);
}

TEST_F(TrackerTest, EmptyAndNanFramesAreLostAndHoldThePose) {
  Tracker tracker(camera_, config_);
  const FrameOutput first = tracker.Step(frames_[0]);
  DepthImage empty(camera_.width, camera_.height);
  DepthImage nan_frame = frames_[1];
  std::fill(nan_frame.depth_mm.begin(), nan_frame.depth_mm.end(),
            std::numeric_limits<float>::quiet_NaN());
  for (const DepthImage* bad : {&empty, &nan_frame}) {
    const FrameOutput out = tracker.Step(*bad);
    EXPECT_TRUE(out.diagnostics.lost);
    EXPECT_EQ(out.theta, first.theta);
    for (const auto& tip : out.fingertips_in_camera) EXPECT_TRUE(tip.allFinite());
  }
  // Tracking resumes on the next good frame.
  const FrameOutput next = tracker.Step(frames_[1]);
  EXPECT_FALSE(next.diagnostics.lost);
  EXPECT_TRUE(next.theta.allFinite());
}

TEST_F(TrackerTest, PartlyNanFrameGivesFiniteOutput) {
  DepthImage frame = frames_[0];
  for (size_t i = 0; i < frame.depth_mm.size(); i += 7)
    frame.depth_mm[i] = std::numeric_limits<float>::quiet_NaN();
  Tracker tracker(camera_, config_);
  const FrameOutput out = tracker.Step(frame);
  EXPECT_TRUE(out.theta.allFinite());
  EXPECT_TRUE(std::isfinite(out.diagnostics.terms.total));
}

TEST_F(TrackerTest, WrongFrameSizeThrows) {
  Tracker tracker(camera_, config_);
  EXPECT_THROW(tracker.Step(DepthImage(160, 120)), std::invalid_argument);
}

TEST_F(TrackerTest, ModelSilhouetteMatchesItsOwnPainting) {
  const HandModel model = MakeHandModel();
  const double iou =
      SilhouetteIoU(ModelSilhouette(model, truth_[0], camera_), DataSilhouette(frames_[0]));
  EXPECT_GT(iou, 0.9);
  HandPose shifted = truth_[0];
  shifted[0] += 30;
  EXPECT_LT(SilhouetteIoU(ModelSilhouette(model, shifted, camera_), DataSilhouette(frames_[0])),
            0.6);
}

// ModelSilhouetteIoU, which draws the model in its box only, gives the full-image IoU's
// value bit for bit: on the painting, off it, partly outside the image, behind the camera.
TEST_F(TrackerTest, ModelSilhouetteIoUIsTheFullImageIoU) {
  const HandModel model = MakeHandModel();
  const std::vector<uint8_t> data = DataSilhouette(frames_[0]);
  HandPose aside = truth_[0], off_image = truth_[0], behind = truth_[0];
  aside[0] += 30, off_image[0] += 150, behind[2] = -300;
  for (const HandPose& theta : {truth_[0], aside, off_image, behind}) {
    EXPECT_EQ(ModelSilhouetteIoU(model, theta, camera_, data),
              SilhouetteIoU(ModelSilhouette(model, theta, camera_), data));
  }
  EXPECT_EQ(ModelSilhouetteIoU(model, behind, camera_, data), 0.0);
  EXPECT_THROW(ModelSilhouetteIoU(model, truth_[0], camera_, std::vector<uint8_t>(10)),
               std::invalid_argument);
}

// Outside the ignored pixels, the IoU of what is left; inside, neither side counts.
TEST(SilhouetteTest, IoUOutsideLeavesTheIgnoredPixelsOut) {
  const std::vector<uint8_t> a = {1, 1, 1, 0, 0, 1}, b = {1, 0, 0, 1, 0, 0};
  EXPECT_DOUBLE_EQ(SilhouetteIoU(a, b), 1.0 / 5);
  const std::vector<uint8_t> ignored = {0, 1, 0, 0, 1, 1};
  EXPECT_DOUBLE_EQ(SilhouetteIoUOutside(a, b, ignored), 1.0 / 3);
  EXPECT_DOUBLE_EQ(SilhouetteIoUOutside(a, b, std::vector<uint8_t>(6, 0)), 1.0 / 5);
  EXPECT_DOUBLE_EQ(SilhouetteIoUOutside(a, b, std::vector<uint8_t>(6, 1)), 0.0);
}

// Near the model (its box grown by half its size) and outside the ignored pixels: the data
// beyond the box and the pixels the other hand's silhouette covers count on neither side.
TEST(SilhouetteTest, IoUNearCountsNearTheModelOutsideTheIgnoredPixels) {
  constexpr int kWidth = 12, kHeight = 4;
  std::vector<uint8_t> model(kWidth * kHeight, 0), data = model, ignored = model;
  auto at = [](int u, int v) { return static_cast<size_t>(v) * kWidth + u; };
  for (int u = 2; u <= 5; ++u) model[at(u, 1)] = model[at(u, 2)] = 1;  // box 4 x 2
  for (int u = 3; u <= 5; ++u) data[at(u, 1)] = data[at(u, 2)] = 1;
  data[at(11, 0)] = data[at(0, 3)] = 1;  // beyond the grown box (u 1-6, v 1-2)
  EXPECT_DOUBLE_EQ(SilhouetteIoUNear(model, data, ignored, kWidth), 6.0 / 8);
  ignored[at(2, 1)] = ignored[at(2, 2)] = 1;  // the model's pixels without data
  EXPECT_DOUBLE_EQ(SilhouetteIoUNear(model, data, ignored, kWidth), 1.0);
  ignored[at(3, 1)] = 1, data[at(1, 1)] = 1;  // a shared pixel, and data in the box
  EXPECT_DOUBLE_EQ(SilhouetteIoUNear(model, data, ignored, kWidth), 5.0 / 6);
  EXPECT_THROW(SilhouetteIoUNear(model, std::vector<uint8_t>(3, 0), ignored, kWidth),
               std::invalid_argument);
}

// HandOnly drops the wrist and forearm Gaussians and nothing else: the fingertips stay
// where they were, and its silhouette is the full model's less the forearm's.
TEST_F(TrackerTest, HandOnlyDropsTheForearmGaussians) {
  const HandModel model = MakeHandModel(1.1, 0.9, 1, 1.2, HandSide::kLeft);
  const HandModel hand = HandOnly(model);
  const auto forearm = std::count_if(model.gaussians.begin(), model.gaussians.end(),
                                     [](const ModelGaussian& g) { return g.forearm; });
  EXPECT_EQ(forearm, 4);
  EXPECT_EQ(hand.gaussians.size(), model.gaussians.size() - forearm);
  EXPECT_TRUE(std::none_of(hand.gaussians.begin(), hand.gaussians.end(),
                           [](const ModelGaussian& g) { return g.forearm; }));
  const SkeletonPose pose = ForwardKinematics(model.shape, truth_[0]);
  const auto tips = ModelFingertips(model, pose), hand_tips = ModelFingertips(hand, pose);
  for (int f = 0; f < kNumFingers; ++f) EXPECT_EQ(tips[f], hand_tips[f]) << f;
  const std::vector<uint8_t> full = ModelSilhouette(model, truth_[0], camera_);
  const std::vector<uint8_t> part = ModelSilhouette(hand, truth_[0], camera_);
  int fewer = 0;
  for (size_t i = 0; i < full.size(); ++i) {
    ASSERT_LE(part[i], full[i]) << i;
    fewer += part[i] < full[i];
  }
  EXPECT_GT(fewer, 100);  // the wrist's disks, about 13 mm at 300-400 mm: hundreds of pixels
}

// The box of the model's disks holds its silhouette and is at most two pixels larger on
// each side (a disk's box is rounded outwards, and its widest row may fall between pixel
// rows); a model behind the camera has none.
TEST_F(TrackerTest, ModelSilhouetteBoxBoundsTheSilhouette) {
  const HandModel model = MakeHandModel();
  for (const HandPose& theta : truth_) {
    const PixelBox box = ModelSilhouetteBox(model, theta, camera_);
    const PixelBox tight = MaskBox(ModelSilhouette(model, theta, camera_), camera_.width);
    ASSERT_FALSE(tight.empty());
    EXPECT_LE(box.u0, tight.u0);
    EXPECT_GE(box.u0, tight.u0 - 2);
    EXPECT_LE(box.v0, tight.v0);
    EXPECT_GE(box.v0, tight.v0 - 2);
    EXPECT_GE(box.u1, tight.u1);
    EXPECT_LE(box.u1, tight.u1 + 2);
    EXPECT_GE(box.v1, tight.v1);
    EXPECT_LE(box.v1, tight.v1 + 2);
  }
  HandPose behind = truth_[0];
  behind[2] = -400;
  EXPECT_TRUE(ModelSilhouetteBox(model, behind, camera_).empty());
}

TEST(LargestComponent, KeepsTheLargestSurfaceAndSplitsAtDepthSteps) {
  DepthImage depth(20, 10);
  for (int v = 0; v < 10; ++v) {
    for (int u = 0; u < 8; ++u) depth.at(u, v) = 400.f + u;                // 80 px, a gentle slope
    for (int u = 12; u < 20; ++u) depth.at(u, v) = v < 5 ? 300.f : 350.f;  // 2 x 40 px
  }
  DepthImage kept = depth;
  KeepLargestComponent(kept, 30);
  for (int v = 0; v < 10; ++v) {
    for (int u = 0; u < 20; ++u) EXPECT_EQ(kept.at(u, v), u < 8 ? depth.at(u, v) : 0.f);
  }
  // Without the 50 mm step the right block (80 px) ties with the left; the first met wins.
  for (int v = 5; v < 10; ++v)
    for (int u = 12; u < 20; ++u) depth.at(u, v) = 310.f;
  depth.at(19, 0) = 0.f;  // now 79 px on the right
  kept = depth;
  KeepLargestComponent(kept, 30);
  EXPECT_EQ(kept.at(3, 3), depth.at(3, 3));
  EXPECT_EQ(kept.at(15, 7), 0.f);
  depth.at(0, 0) = depth.at(1, 0) = 0.f;  // the left one smaller: 78 px
  kept = depth;
  KeepLargestComponent(kept, 30);
  EXPECT_EQ(kept.at(3, 3), 0.f);
  EXPECT_EQ(kept.at(15, 7), 310.f);
}

TEST(LargestComponent, OffByDefaultAndConfigurable) {
  TrackerConfig c;
  EXPECT_EQ(c.preprocess.component_step_mm, 0);
  EXPECT_FALSE(c.optimizer.palm_away_hypotheses);
  EXPECT_TRUE(SetConfigField(c, "preprocess.component_step_mm", "30"));
  EXPECT_TRUE(SetConfigField(c, "init.palm_away", "true"));
  EXPECT_FALSE(c.Check().has_value());
  c.preprocess.component_step_mm = -1;
  ASSERT_TRUE(c.Check().has_value());
  EXPECT_NE(c.Check()->find("component_step_mm"), std::string::npos);
}

TEST(Tracker, PalmAwayHypothesesFindTheBackOfTheHand) {
  // The hand turned 180 degrees about its long axis: the back towards the camera, the
  // thumb on the other side of the image.
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const HandModel model = MakeHandModel();
  HandPose truth = OpenHandAt(-20, 60, 380);
  truth[4] = std::numbers::pi;  // about the hand's y axis
  const DepthImage frame = PaintModel(model, truth, camera);
  const auto tips = ModelFingertips(model, ForwardKinematics(model.shape, truth));
  auto error = [&](bool palm_away) {
    TrackerConfig config;
    config.user_fit.enabled = false;
    // A right hand's back looks like a left hand's palm (hands.side = auto would take the
    // left model here: 10 mm, on one frame): this test is of the right model's hypotheses.
    config.hands.side = "right";
    config.optimizer.palm_away_hypotheses = palm_away;
    const FrameOutput out = Tracker(camera, config).Step(frame);
    double err = 0;
    for (int i = 0; i < kNumFingers; ++i) err += (out.fingertips_in_camera[i] - tips[i]).norm() / 5;
    return err;
  };
  const double with_away = error(true);
  EXPECT_LT(with_away, 25.0);  // measured 19 mm (the fingers flex towards the camera)
  EXPECT_GT(error(false), with_away + 20.0);  // measured 75 mm: thumb on the wrong side
}

TEST(TrackerConfig, RecoveryHypothesesAndStepCarryAreChecked) {
  TrackerConfig c;
  EXPECT_EQ(c.recovery.turns, 1);
  EXPECT_EQ(c.recovery.shifts, 2);
  EXPECT_TRUE(c.optimizer.carry_steps);
  EXPECT_TRUE(SetConfigField(c, "recovery.turns", "5"));
  EXPECT_TRUE(SetConfigField(c, "step.carry", "false"));
  EXPECT_TRUE(SetConfigField(c, "step.carry_floor", "0.5"));
  EXPECT_FALSE(c.Check().has_value());
  for (const int bad : {0, kMaxHypothesisTurns + 1}) {
    c.recovery.turns = bad;
    ASSERT_TRUE(c.Check().has_value());
    EXPECT_NE(c.Check()->find("recovery.turns"), std::string::npos);
  }
  c.recovery.turns = 1;
  for (const int bad : {0, kMaxHypothesisShifts + 1}) {
    c.recovery.shifts = bad;
    ASSERT_TRUE(c.Check().has_value());
    EXPECT_NE(c.Check()->find("recovery.shifts"), std::string::npos);
  }
  c.recovery.shifts = 2;
  EXPECT_EQ(c.recovery.second_look_iterations, 0);
  EXPECT_TRUE(SetConfigField(c, "recovery.second_look_iterations", "20"));
  EXPECT_FALSE(c.Check().has_value());
  c.recovery.second_look_iterations = -1;
  ASSERT_TRUE(c.Check().has_value());
  EXPECT_NE(c.Check()->find("recovery.second_look_iterations = -1"), std::string::npos)
      << *c.Check();
  c.recovery.second_look_iterations = 0;
  EXPECT_TRUE(SetConfigField(c, "recovery.max_col", "0"));
  EXPECT_FALSE(c.Check().has_value());
  for (const double bad : {-0.001, std::numeric_limits<double>::quiet_NaN()}) {
    c.recovery.max_col = bad;
    ASSERT_TRUE(c.Check().has_value());
    EXPECT_NE(c.Check()->find("recovery.max_col"), std::string::npos);
  }
  c.recovery.max_col = 0.005;
  EXPECT_TRUE(SetConfigField(c, "recovery.finger_shift_mm", "18"));
  EXPECT_FALSE(c.Check().has_value());
  c.recovery.finger_shift_mm = -1;
  ASSERT_TRUE(c.Check().has_value());
  EXPECT_NE(c.Check()->find("recovery.finger_shift_mm"), std::string::npos);
  c.recovery.finger_shift_mm = 0;
  EXPECT_EQ(c.recovery.min_leaf_px, 8);
  EXPECT_TRUE(SetConfigField(c, "recovery.min_leaf_px", "2"));
  EXPECT_FALSE(c.Check().has_value());
  // Not a power of two; finer than the tracking mixture; coarser than the root cells.
  for (const int bad : {6, 1, 32}) {
    c.recovery.min_leaf_px = bad;
    ASSERT_TRUE(c.Check().has_value()) << bad;
    EXPECT_NE(c.Check()->find("recovery.min_leaf_px"), std::string::npos);
  }
  c.recovery.min_leaf_px = 8;
  // The race: at least one candidate kept; as many iterations as a full run is no race.
  EXPECT_EQ(c.recovery.race_iterations, 0);
  EXPECT_EQ(c.recovery.race_keep, 2);
  EXPECT_TRUE(SetConfigField(c, "recovery.race_iterations", "30"));
  EXPECT_TRUE(SetConfigField(c, "recovery.race_keep", "1"));
  EXPECT_FALSE(c.Check().has_value());
  for (const auto& [key, value] :
       {std::pair{"recovery.race_iterations", "-1"}, std::pair{"recovery.race_keep", "0"}}) {
    TrackerConfig bad = c;
    EXPECT_TRUE(SetConfigField(bad, key, value));
    ASSERT_TRUE(bad.Check().has_value()) << key << " = " << value;
    EXPECT_NE(bad.Check()->find(key), std::string::npos) << *bad.Check();
  }
  c.optimizer.carry_floor = 0;
  ASSERT_TRUE(c.Check().has_value());
  EXPECT_NE(c.Check()->find("step.carry_floor"), std::string::npos);
}

}  // namespace
}  // namespace handtrack
