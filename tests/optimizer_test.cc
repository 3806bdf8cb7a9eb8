// The per-frame optimiser (gradient_ascent.h), the user-model fit (user_model_fit.h) and
// the hand blob (hand_blob.h), on depth images of the tracker's own model, whose truth is
// known exactly (test_scenes.h).
#include <gtest/gtest.h>

#include <cmath>

#include "test_scenes.h"
#include "tracker/gradient_ascent.h"
#include "tracker/hand_blob.h"
#include "tracker/lbfgs_ascent.h"
#include "tracker/preprocess.h"
#include "tracker/silhouette.h"
#include "tracker/tracker_config.h"
#include "tracker/user_model_fit.h"

namespace handtrack {
namespace {

using testing_scenes::OpenHandAt;
using testing_scenes::PaintModel;

// Mean distance of the model's Gaussian centres at two poses, mm.
double MeanCentreDistanceMm(const HandModel& model, const HandPose& a, const HandPose& b) {
  const auto ca = GaussianCentres(model, ForwardKinematics(model.shape, a));
  const auto cb = GaussianCentres(model, ForwardKinematics(model.shape, b));
  double sum = 0;
  for (size_t j = 0; j < ca.size(); ++j) sum += (ca[j] - cb[j]).norm();
  return sum / ca.size();
}

class OptimizerTest : public testing::Test {
 protected:
  void SetUp() override {
    camera_ = Senz3dIntrinsics();
    truth_ = OpenHandAt(5, 60, 330);
  }

  // The frame of `model` at truth_, filtered as the tracker does, and its mixture with
  // root cells of root_px.
  void Paint(const HandModel& model, int root_px = PreprocessOptions{}.max_leaf_px) {
    filtered_ = FilterDepth(PaintModel(model, truth_, camera_), {});
    PreprocessOptions options;
    options.max_leaf_px = root_px;
    image_ = BuildImageMixture(filtered_, camera_, options);
  }

  ObjectiveContext Context(const HandModel& model) const {
    return {&image_, &camera_, &model, &objective_, ModelSelfOverlap(model, 0.5), {}, {}};
  }

  // The truth moved 8 mm across and 6 mm in depth, turned by 0.1 rad, two fingers off.
  HandPose Perturbed() const {
    HandPose start = truth_;
    start[0] += 8, start[2] += 6;
    start = Retract(start, 0.1 * HandPose::Unit(5));
    start[FingerParam(kIndex, 1)] += 0.3;
    start[FingerParam(kRing, 2)] -= 0.25;
    return start;
  }

  CameraIntrinsics camera_;
  HandPose truth_;
  DepthImage filtered_;
  ImageMixture image_;
  ObjectiveOptions objective_;
};

// Both step rules climb E and move towards the truth; the pose returned is never worse
// than the start; the counts say what was done.
TEST_F(OptimizerTest, BothStepRulesClimbTowardsTheTruth) {
  const HandModel model = MakeHandModel();
  Paint(model);
  const ObjectiveContext ctx = Context(model);
  const HandPose start = Perturbed();
  const double start_e = EvaluateObjective(ctx, start).total;
  const double start_mm = MeanCentreDistanceMm(model, start, truth_);
  ASSERT_GT(start_mm, 8);
  for (const bool per_parameter : {true, false}) {
    OptimizerOptions options;
    options.per_parameter_steps = per_parameter;
    const AscentResult r = MaximiseObjective(ctx, start, options, 40);
    const std::string rule = per_parameter ? "per-parameter steps" : "one step length";
    EXPECT_EQ(r.iterations, 40) << rule;
    EXPECT_GT(r.accepted, 0) << rule;
    EXPECT_LE(r.accepted, r.iterations) << rule;
    EXPECT_GT(r.terms.total, start_e) << rule;
    EXPECT_NEAR(r.terms.total, EvaluateObjective(ctx, r.theta).total, 1e-12) << rule;
    EXPECT_LT(MeanCentreDistanceMm(model, r.theta, truth_), 0.5 * start_mm) << rule;
  }
}

// Started at the truth, the pose returned is never worse than it; zero iterations return
// the start as it was. (E's maximum on the model's own painting is not at the truth: the
// leaves' depth is the mean of the painted sphere caps, c_z - 2 sigma / 3, the model's is
// c_z - sigma, the paper's. 200 iterations end 5 mm off, 3 mm deeper; with 2 sigma / 3 they
// end at the truth, but on synthdev that was worse, 13.08 against 12.55 mm.)
TEST_F(OptimizerTest, NeverReturnsWorseThanTheStartAndZeroIterationsReturnIt) {
  const HandModel model = MakeHandModel();
  Paint(model);
  const ObjectiveContext ctx = Context(model);
  // E evaluated as the ascent evaluates it, with its gradient: the sums with and without
  // the gradient may round apart in the last bits (-ffast-math's vectorised loops; seen on
  // an AVX-512 machine).
  HandPose grad;
  const AscentResult still = MaximiseObjective(ctx, truth_, OptimizerOptions{}, 10);
  EXPECT_GE(still.terms.total, EvaluateObjective(ctx, truth_, &grad).total);
  const HandPose start = Perturbed();
  const AscentResult none = MaximiseObjective(ctx, start, OptimizerOptions{}, 0);
  EXPECT_EQ(none.iterations, 0);
  EXPECT_EQ(none.theta, start);
  EXPECT_EQ(none.terms.total, EvaluateObjective(ctx, start, &grad).total);
}

// Until converged (max_iterations): from a perturbed start the ascent goes on past the
// fixed count and ends higher; started where the fixed count ended it converged, it stops
// within a few iterations; it never passes max_iterations, and 0 is the fixed count.
TEST_F(OptimizerTest, GoesOnUntilConvergedUpToTheCap) {
  const HandModel model = MakeHandModel();
  Paint(model);
  const ObjectiveContext ctx = Context(model);
  OptimizerOptions options;
  const HandPose start = Perturbed();
  const AscentResult fixed = MaximiseObjective(ctx, start, options, 10);
  EXPECT_EQ(fixed.iterations, 10);
  EXPECT_EQ(MaximiseObjective(ctx, start, options, 10, nullptr, 0).iterations, 10);
  const AscentResult longer = MaximiseObjective(ctx, start, options, 10, nullptr, 40);
  EXPECT_GT(longer.iterations, 10);
  EXPECT_LE(longer.iterations, 40);
  EXPECT_GT(longer.terms.total, fixed.terms.total);
  // Converged: a long run's end, with its own small steps, barely moves.
  const AscentResult settled = MaximiseObjective(ctx, start, options, 200);
  const AscentResult again = MaximiseObjective(ctx, settled.theta, options, 1, &settled.steps, 40);
  EXPECT_LT(again.iterations, 10);
  // A tolerance no gain reaches: the fixed count; a tolerance of 0: the cap.
  options.converge_tol = 1e9;
  EXPECT_EQ(MaximiseObjective(ctx, start, options, 10, nullptr, 40).iterations, 10);
  options.converge_tol = 0;
  EXPECT_EQ(MaximiseObjective(ctx, start, options, 10, nullptr, 40).iterations, 40);
}

// L-BFGS (a tracked frame's rule by default): from the perturbed start it climbs E and
// moves towards the truth, never returns worse than the start, keeps to the iteration
// counts as the per-parameter rule does, and in the same number of evaluations of E ends
// higher than that rule and nearer the truth (coupled parameters: the reason it is used).
// The frame's mixture has the 16 px root cells it was written with: on 8 px ones (the
// tracked frames' default since) the per-parameter rule ends 1% higher in E after 10
// evaluations here (L-BFGS still nearer the truth), though on synthdev's four draws L-BFGS
// still wins with 8 px roots (10.96 mm against 11.85, jittered with 4 seeds each).
TEST_F(OptimizerTest, LbfgsClimbsFasterThanPerParameterSteps) {
  const HandModel model = MakeHandModel();
  Paint(model, 16);
  const ObjectiveContext ctx = Context(model);
  const HandPose start = Perturbed();
  const double start_mm = MeanCentreDistanceMm(model, start, truth_);
  OptimizerOptions options;
  for (const int n : {10, 20}) {
    const AscentResult lbfgs = LbfgsAscent(ctx, start, options, n, 0);
    const AscentResult rprop = MaximiseObjective(ctx, start, options, n);
    EXPECT_EQ(lbfgs.iterations, n);
    EXPECT_GT(lbfgs.accepted, 0);
    EXPECT_NEAR(lbfgs.terms.total, EvaluateObjective(ctx, lbfgs.theta).total, 1e-12);
    EXPECT_GT(lbfgs.terms.total, rprop.terms.total) << n << " evaluations";
    const double lbfgs_mm = MeanCentreDistanceMm(model, lbfgs.theta, truth_);
    EXPECT_LT(lbfgs_mm, MeanCentreDistanceMm(model, rprop.theta, truth_)) << n << " evaluations";
    EXPECT_LT(lbfgs_mm, 0.5 * start_mm);
  }
  // Until converged: past the fixed count, never past the cap; started where such a run
  // ended, it stops within a few evaluations; a tolerance of 0 runs to the cap.
  const AscentResult longer = LbfgsAscent(ctx, start, options, 10, 40);
  EXPECT_GE(longer.iterations, 10);
  EXPECT_LE(longer.iterations, 40);
  const AscentResult settled = LbfgsAscent(ctx, longer.theta, options, 1, 40);
  EXPECT_LT(settled.iterations, 10);
  EXPECT_GE(settled.terms.total, longer.terms.total);
  options.converge_tol = 0;
  EXPECT_EQ(LbfgsAscent(ctx, start, options, 10, 40).iterations, 40);
  EXPECT_EQ(LbfgsAscent(ctx, start, options, 0, 0).iterations, 0);
}

// A frame of the model itself at a length and width off the default, on the search's
// grid: the fit, from the default scales and the true pose, finds them within one grid
// step (0.069); the model it fits covers the data's silhouette better than the default.
TEST_F(OptimizerTest, UserModelFitFindsTheLengthAndWidthOfItsOwnModel) {
  TrackerConfig config;
  const UserFitOptions& o = config.user_fit;
  const double grid = (o.max_scale - o.min_scale) / (o.candidates - 1);
  UserScales truth_scales;
  truth_scales.length = o.min_scale + grid;     // 0.86875
  truth_scales.width = o.min_scale + 5 * grid;  // 1.14375
  const HandModel painted = MakeHandModel(truth_scales);
  Paint(painted);
  const HandModel default_model = MakeHandModel();
  const ObjectiveContext ctx = Context(default_model);
  const std::vector<uint8_t> data_silhouette = DataSilhouette(filtered_);
  const UserFitResult fit =
      FitUserModel(ctx, {{image_, data_silhouette, truth_}}, UserScales{}, config);
  EXPECT_NEAR(fit.scales.length, truth_scales.length, grid + 1e-9);
  EXPECT_NEAR(fit.scales.width, truth_scales.width, grid + 1e-9);
  EXPECT_EQ(fit.evaluations, 4 * o.candidates * o.rounds);
  ASSERT_EQ(fit.thetas.size(), 1u);
  const double default_iou =
      SilhouetteIoU(ModelSilhouette(default_model, truth_, camera_), data_silhouette);
  EXPECT_GT(fit.score, default_iou + 0.05);
}

// With user_fit.finger_length, a fifth scale: the fingers' length alone, found the same way
// on a model whose fingers alone are short.
TEST_F(OptimizerTest, UserModelFitFindsTheFingerLengthOfItsOwnModel) {
  TrackerConfig config;
  config.user_fit.finger_length = true;
  const UserFitOptions& o = config.user_fit;
  const double grid = (o.max_scale - o.min_scale) / (o.candidates - 1);
  UserScales truth_scales;
  truth_scales.fingers = o.min_scale + 2 * grid;  // 0.9375
  Paint(MakeHandModel(truth_scales));
  const HandModel default_model = MakeHandModel();
  const ObjectiveContext ctx = Context(default_model);
  const UserFitResult fit =
      FitUserModel(ctx, {{image_, DataSilhouette(filtered_), truth_}}, UserScales{}, config);
  EXPECT_NEAR(fit.scales.fingers, truth_scales.fingers, grid + 1e-9);
  EXPECT_NEAR(fit.scales.length, 1, grid + 1e-9);
  EXPECT_EQ(fit.evaluations, 5 * o.candidates * o.rounds);
}

// The blob of an upright open hand: its pixels, a centroid between the wrist and the
// fingertips over the middle of the hand, the first axis along the hand and ends a hand's
// length apart; nothing in range, no blob.
TEST_F(OptimizerTest, HandBlobOfAnUprightHand) {
  const HandModel model = MakeHandModel();
  const DepthImage depth = PaintModel(model, truth_, camera_);
  const HandBlob blob = FindHandBlob(depth, camera_, 150, 600);
  int painted = 0;
  for (float d : depth.depth_mm) painted += d > 0;
  EXPECT_EQ(blob.pixels, painted);
  // theta's rotation is the identity: the hand's axes are the camera's.
  const Eigen::Vector3d wrist = truth_.head<3>();
  const Eigen::Vector3d tip = ForwardKinematics(model.shape, truth_).tip_in_camera[kMiddle];
  const Eigen::Vector3d c = blob.centroid_in_camera;
  EXPECT_LT(c.y(), wrist.y());
  EXPECT_GT(c.y(), tip.y());
  EXPECT_LT(std::abs(c.x() - (wrist + PalmCentreInHand(model)).x()), 20);
  EXPECT_LT(std::abs(c.z() - wrist.z()), 30);
  EXPECT_GT(std::abs(blob.principal_axes.col(0).y()), 0.9);
  const double length = (blob.axis_ends_in_camera[1] - blob.axis_ends_in_camera[0]).norm();
  EXPECT_GT(length, 150);
  EXPECT_LT(length, 240);
  EXPECT_GE(blob.spread_mm[0], blob.spread_mm[1]);
  EXPECT_GE(blob.spread_mm[1], blob.spread_mm[2]);
  EXPECT_EQ(FindHandBlob(depth, camera_, 400, 600).pixels, 0);  // the hand is at 330 mm
}

}  // namespace
}  // namespace handtrack
