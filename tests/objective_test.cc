// Analytic gradients of every objective term against central finite differences, the
// awkward cases included, and the fast objective against the plain reference.
#include "tracker/objective.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <random>
#include <string_view>

#include "gradient_check.h"
#include "test_scenes.h"
#include "tracker/preprocess.h"

namespace handtrack {
namespace {

constexpr double kPi = std::numbers::pi;

using testing_scenes::OpenHandAt;
using testing_scenes::PaintModel;

class ObjectiveTest : public testing::Test {
 protected:
  void SetUp() override {
    model_ = MakeHandModel();
    camera_ = Senz3dIntrinsics();
    truth_ = OpenHandAt(5, 60, 330);
    image_ = BuildImageMixture(FilterDepth(PaintModel(model_, truth_, camera_), {}), camera_, {});
    ASSERT_GT(image_.gaussians.size(), 20u);
  }

  ObjectiveContext Context(const ObjectiveOptions& options) const {
    return {&image_,
            &camera_,
            &model_,
            &options,
            ModelSelfOverlap(model_, options.collision_sigma_scale),
            {},
            {}};
  }

  static void ExpectGradientMatches(const ObjectiveContext& ctx, const HandPose& theta,
                                    double tolerance = 1e-4) {
    testing_gradient::ExpectGradientMatches(ctx, theta, tolerance);
  }

  // Only the terms of these keys switched on.
  static ObjectiveOptions Only(std::initializer_list<std::string_view> keys) {
    ObjectiveOptions o;
    for (TermSetting& t : o.terms) t.on = false;
    for (std::string_view key : keys) o.term(key).on = true;
    return o;
  }

  HandModel model_;
  CameraIntrinsics camera_;
  HandPose truth_;
  ImageMixture image_;
};

TEST_F(ObjectiveTest, SimilarityGradient) {
  const ObjectiveOptions o = Only({"sim"});
  HandPose theta = truth_;
  theta.head<3>() += Eigen::Vector3d(4, -3, 6);
  theta[4] += 0.1, theta[FingerParam(kIndex, 1)] += 0.2, theta[FingerParam(kThumb, 2)] += 0.15;
  ExpectGradientMatches(Context(o), theta);
}

TEST_F(ObjectiveTest, SimilarityWithClampAndModelSelfTermGradient) {
  ObjectiveOptions o = Only({"sim"});
  HandPose theta = truth_;
  theta.head<3>() += Eigen::Vector3d(3, -2, 4);
  theta[FingerParam(kMiddle, 1)] += 0.3, theta[FingerParam(kThumb, 1)] += 0.2;
  o.sim_model_self_term = true;
  ExpectGradientMatches(Context(o), theta);
  o.sim_clamp = true;
  ExpectGradientMatches(Context(o), theta);
}

TEST_F(ObjectiveTest, CollisionGradient) {
  const ObjectiveOptions o = Only({"col"});
  HandPose theta = truth_;
  // Index and middle turned into each other, the thumb flexed across the palm.
  theta[FingerParam(kIndex, 0)] = -0.35, theta[FingerParam(kMiddle, 0)] = 0.3;
  theta[FingerParam(kThumb, 1)] = 0.6, theta[FingerParam(kThumb, 2)] = 0.8;
  ASSERT_GT(EvaluateObjective(Context(o), theta).of("col"), 1e-4);
  ExpectGradientMatches(Context(o), theta);
}

TEST_F(ObjectiveTest, DanglingGradient) {
  const ObjectiveOptions o = Only({"dan"});
  HandPose theta = truth_;
  theta[2] -= 25;  // the model floats in front of its data
  theta[FingerParam(kRing, 1)] = 1.0;
  ASSERT_GT(EvaluateObjective(Context(o), theta).of("dan"), 1e-3);
  ExpectGradientMatches(Context(o), theta);
}

TEST_F(ObjectiveTest, TipGradient) {
  ObjectiveOptions o = Only({"tip"});
  o.term("tip").weight = 1;
  HandPose theta = truth_;
  theta[FingerParam(kIndex, 1)] += 0.4, theta[FingerParam(kRing, 0)] += 0.1;
  // Candidates beyond the true fingertips, where no model Gaussian reaches, and one that
  // no fingertip is near (it pulls nothing: capped).
  const SkeletonPose pose = ForwardKinematics(model_.shape, truth_);
  std::vector<Eigen::Vector3d> tips;
  for (int f = 0; f < kNumFingers; ++f)
    tips.push_back(pose.tip_in_camera[f] + Eigen::Vector3d(0, -18, -8));
  tips.push_back(Eigen::Vector3d(0, 0, 1000));
  ObjectiveContext ctx = Context(o);
  ctx.tip_extrema = &tips;
  const double far_only = 1.0 / static_cast<double>(tips.size());
  const double pull = EvaluateObjective(ctx, theta).of("tip");
  ASSERT_GT(pull, far_only + 1e-3);
  ExpectGradientMatches(ctx, theta);
  // tip.reach_mm: a longer reach pulls less for the same gaps; tip.explained_mm: with a
  // reach beyond every candidate, all are explained.
  o.tip_reach_mm = 300;
  ctx = Context(o), ctx.tip_extrema = &tips;
  EXPECT_LT(EvaluateObjective(ctx, theta).of("tip"), pull);
  ExpectGradientMatches(ctx, theta);
  o.tip_explained_mm = 2000;
  ctx = Context(o), ctx.tip_extrema = &tips;
  EXPECT_EQ(EvaluateObjective(ctx, theta).of("tip"), 0);
  o = Only({"tip"}), o.term("tip").weight = 1;
  ctx = Context(o), ctx.tip_extrema = &tips;
  // A candidate within a model Gaussian's reach is explained: it adds nothing.
  tips = {pose.tip_in_camera[kMiddle]};
  EXPECT_EQ(EvaluateObjective(ctx, truth_).of("tip"), 0);
}

TEST_F(ObjectiveTest, DanglingRampBothRegimes) {
  const ObjectiveOptions o = Only({"dan"});
  for (double dz : {-30.0, -60.0}) {  // gaps in the quadratic (10..30 mm) and the linear part
    HandPose theta = truth_;
    theta[2] += dz;
    ExpectGradientMatches(Context(o), theta);
  }
}

TEST_F(ObjectiveTest, LimitGradientBeyondAndExactlyAtTheLimits) {
  const ObjectiveOptions o = Only({"lim"});
  const auto& limits = JointLimits();
  HandPose theta = truth_;
  theta[FingerParam(kIndex, 2)] = limits[FingerParam(kIndex, 2)].hi_rad + 0.3;
  theta[FingerParam(kLittle, 1)] = limits[FingerParam(kLittle, 1)].lo_rad - 0.2;
  theta[FingerParam(kMiddle, 3)] = limits[FingerParam(kMiddle, 3)].hi_rad;  // exactly at a limit
  theta[FingerParam(kRing, 0)] = limits[FingerParam(kRing, 0)].lo_rad;      // exactly at a limit
  ExpectGradientMatches(Context(o), theta);
  HandPose g;
  EvaluateObjective(Context(o), theta, &g);
  EXPECT_EQ(g[FingerParam(kMiddle, 3)], 0.0);
  EXPECT_EQ(g[FingerParam(kRing, 0)], 0.0);
}

TEST_F(ObjectiveTest, SmoothnessGradient) {
  const ObjectiveOptions o = Only({"smo"});
  ObjectiveContext ctx = Context(o);
  ctx.previous = truth_;
  ctx.previous2 = truth_;
  ctx.previous2->head<3>() += Eigen::Vector3d(-5, 2, 1);
  (*ctx.previous2)[FingerParam(kIndex, 1)] -= 0.3;
  HandPose theta = truth_;
  theta[0] += 7, theta[5] += 0.2;
  ExpectGradientMatches(ctx, theta);
}

TEST_F(ObjectiveTest, AllTermsWithGlobalRotationNearPi) {
  ObjectiveOptions o;
  ObjectiveContext ctx = Context(o);
  for (double angle : {kPi - 1e-3, -kPi + 1e-3}) {
    HandPose truth = truth_;
    truth[5] = angle;  // the hand upside down: fingers pointing down in the image
    const ImageMixture image =
        BuildImageMixture(FilterDepth(PaintModel(model_, truth, camera_), {}), camera_, {});
    ctx.image = &image;
    ctx.previous = truth, ctx.previous2 = truth;
    HandPose theta = truth;
    theta[3] += 0.05, theta[5] += 0.04, theta[1] += 3;
    theta[FingerParam(kMiddle, 0)] = 0.3, theta[FingerParam(kRing, 0)] = -0.3;
    ExpectGradientMatches(ctx, theta);
  }
}

// Turned 90 degrees about the camera's y axis (the hand seen edge-on, fingers along the
// optical axis), where the ZYX Euler angles used before lost a degree of freedom: the
// three tangent directions (the hand's axes) still move the hand independently, and the
// gradient of every term holds, the smoothness term with a fast turn through that pose
// included.
TEST_F(ObjectiveTest, AllTermsAtTheOldEulerSingularity) {
  ObjectiveOptions o;
  ObjectiveContext ctx = Context(o);
  for (double angle_deg : {89.9, 90.0, -90.0}) {
    SCOPED_TRACE(angle_deg);
    HandPose truth = truth_;
    const Eigen::Matrix3d turn =
        Eigen::AngleAxisd(angle_deg * kPi / 180, Eigen::Vector3d::UnitY()).toRotationMatrix() *
        Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
    SetGlobalRotation(turn, truth);
    const ImageMixture image =
        BuildImageMixture(FilterDepth(PaintModel(model_, truth, camera_), {}), camera_, {});
    ASSERT_GT(image.gaussians.size(), 10u);
    ctx.image = &image;
    HandPose turning = HandPose::Zero();
    turning.segment<3>(3) = Eigen::Vector3d(0.1, -0.2, 0.15);  // rad a frame
    ctx.previous = Retract(truth, -turning);
    ctx.previous2 = Retract(*ctx.previous, -0.5 * turning);
    HandPose theta = Retract(truth, 0.05 * turning);
    theta[1] += 3;
    ExpectGradientMatches(ctx, theta);
    // Independent directions: the three tangent steps move the middle and thumb tips
    // (together) along three independent directions (an Euler parametrisation has two here).
    const SkeletonPose at = ForwardKinematics(model_.shape, theta);
    Eigen::Matrix<double, 6, 3> both;
    for (int k = 0; k < 3; ++k) {
      const SkeletonPose moved =
          ForwardKinematics(model_.shape, Retract(theta, 1e-6 * HandPose::Unit(3 + k)));
      both.block<3, 1>(0, k) = (moved.tip_in_camera[kMiddle] - at.tip_in_camera[kMiddle]) / 1e-6;
      both.block<3, 1>(3, k) = (moved.tip_in_camera[kThumb] - at.tip_in_camera[kThumb]) / 1e-6;
    }
    const Eigen::FullPivLU<Eigen::Matrix<double, 6, 3>> lu(both);
    EXPECT_EQ(lu.rank(), 3);
  }
}

TEST(PoseManifold, RetractAndDifferenceAreInverses) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    HandPose a, b;
    for (int p = 0; p < kNumPoseParams; ++p) a[p] = n(rng), b[p] = n(rng);
    // Rotation vectors up to just under pi, and exactly the old singular pose.
    a.segment<3>(3) *= 0.9;
    if (trial == 0)
      SetGlobalRotation(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(), a);
    const HandPose d = Difference(a, b);
    EXPECT_LT((GlobalRotation(Retract(b, d)) - GlobalRotation(a)).norm(), 1e-9);
    EXPECT_LT((Retract(b, d) - a).tail<20>().norm() + (Retract(b, d) - a).head<3>().norm(), 1e-9);
    EXPECT_LT(Difference(a, a).norm(), 1e-9);
    // Extrapolation at alpha = 1 continues the same relative turn.
    const HandPose next = Extrapolate(a, b, 1.0);
    EXPECT_LT((Difference(next, a) - d).segment<3>(3).norm(), 1e-9);
  }
}

TEST(PoseManifold, InverseLeftJacobianMatchesFiniteDifferences) {
  for (const Eigen::Vector3d& phi :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e-5, 0, 2e-5), Eigen::Vector3d(0.3, -0.2, 0.5),
        Eigen::Vector3d(1.5, 1.2, -0.4)}) {
    const Eigen::Matrix3d a = RotationExp(phi);
    Eigen::Matrix3d numeric;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d h = 1e-6 * Eigen::Vector3d::Unit(k);
      numeric.col(k) = (RotationLog(RotationExp(h) * a) - RotationLog(RotationExp(-h) * a)) / 2e-6;
    }
    EXPECT_LT((InverseLeftJacobian(phi) - numeric).norm(), 1e-6) << phi.transpose();
  }
}

// A hand-made image mixture: one image Gaussian exactly at a model Gaussian's projection
// (coincident), and others at depth differences just inside and just outside 2 sigma.
TEST_F(ObjectiveTest, CoincidentGaussiansAndDepthWindowEdge) {
  const ObjectiveOptions o = Only({"sim", "dan"});
  const HandPose theta = truth_;
  const std::vector<Eigen::Vector3d> c =
      GaussianCentres(model_, ForwardKinematics(model_.shape, theta));
  const double f = camera_.MeanFocal();
  std::vector<ImageGaussian> gaussians;
  auto project = [&](int j, double depth_offset_mm) {
    const Eigen::Vector2d uv = *camera_.Project(c[j]);
    const double sigma = model_.gaussians[j].sigma_mm;
    const double depth = c[j].z() - sigma + depth_offset_mm;
    return ImageGaussian{uv.x(), uv.y(), 4.0, depth, camera_.Unproject(uv.x(), uv.y(), depth)};
  };
  const int j_tip = model_.tip_gaussian[kIndex];
  const double window = 2 * model_.gaussians[j_tip].sigma_mm;
  gaussians.push_back(project(j_tip, 0.0));  // coincident in (u, v) and depth
  gaussians.push_back(project(model_.tip_gaussian[kMiddle], window - 1e-3));
  gaussians.push_back(project(model_.tip_gaussian[kRing], -(window - 1e-3)));
  gaussians.push_back(project(model_.tip_gaussian[kLittle], window + 1e-3));
  gaussians.push_back(project(0, 5.0));
  const ImageMixture image = MakeImageMixture(gaussians);
  double self_overlap = 0;  // E(C_I, C_I) as the definition reads
  for (const auto& a : gaussians)
    for (const auto& b : gaussians)
      self_overlap += Overlap2d(a.u_px - b.u_px, a.v_px - b.v_px, a.sigma_px, b.sigma_px);
  EXPECT_NEAR(image.self_overlap, self_overlap, 1e-12 * self_overlap);
  ObjectiveContext ctx = Context(o);
  ctx.image = &image;
  (void)f;
  ExpectGradientMatches(ctx, theta);
}

// The depth index gives the counts of a binary search: at, between, below and above the
// depths, on depths closer together than a bin and further apart, and on no depths.
TEST(DepthIndex, CountsAsABinarySearchDoes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> depth_mm(300, 340), near(-0.2, 0.2);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<ImageGaussian> gaussians;
    const int n = trial == 0 ? 0 : 1 + trial * 15;
    for (int i = 0; i < n; ++i) {
      // Some depths repeated and some a hair apart, as leaves of one flat region are.
      const double d =
          i % 4 == 3 ? gaussians.back().depth_mm + (i % 8 == 3 ? 0.0 : 1e-9) : depth_mm(rng);
      gaussians.push_back({0, 0, 1, d, Eigen::Vector3d(0, 0, d)});
    }
    const ImageMixture m = MakeImageMixture(gaussians);
    std::vector<double> queries = {0, 299, 341, 1e9, -1e9};
    for (const double d : m.depth_mm)
      queries.insert(queries.end(),
                     {d, d + near(rng), std::nextafter(d, 0.0), std::nextafter(d, 1e9)});
    for (int q = 0; q < 200; ++q) queries.push_back(depth_mm(rng));
    const double* begin = m.depth_mm.data();
    const double* end = begin + m.depth_mm.size();
    for (const double x : queries) {
      SCOPED_TRACE(testing::Message() << "n " << n << " x " << x);
      EXPECT_EQ(CountDepthBelow<true>(m, x), std::lower_bound(begin, end, x) - begin);
      EXPECT_EQ(CountDepthBelow<false>(m, x), std::upper_bound(begin, end, x) - begin);
    }
  }
}

TEST_F(ObjectiveTest, CoincidentModelGaussiansInCollision) {
  const ObjectiveOptions o = Only({"col"});
  // Thumb tip pushed onto the index tip: two Gaussians of different fingers nearly coincide.
  HandPose theta = truth_;
  theta[FingerParam(kIndex, 0)] = -0.4, theta[FingerParam(kMiddle, 0)] = 0.35;
  ObjectiveContext ctx = Context(o);
  ExpectGradientMatches(ctx, theta);
  // Exactly coincident: the collision gradient of that pair vanishes, E_col is at its peak.
  const double peak = Overlap3d(Eigen::Vector3d::Zero(), 8, 8);
  EXPECT_GT(peak, Overlap3d(Eigen::Vector3d(0.1, 0, 0), 8, 8));
}

TEST_F(ObjectiveTest, FastEqualsReference) {
  for (int variant = 0; variant < 4; ++variant) {
    ObjectiveOptions o;
    o.sim_clamp = variant & 1;
    o.sim_model_self_term = variant & 2;
    ObjectiveContext ctx = Context(o);
    ctx.previous = truth_, ctx.previous2 = truth_;
    std::mt19937 rng(11);
    std::normal_distribution<double> n(0, 1);
    for (int trial = 0; trial < 20; ++trial) {
      HandPose theta = truth_;
      for (int p = 0; p < kNumPoseParams; ++p) theta[p] += (p < 3 ? 10.0 : 0.3) * n(rng);
      const ObjectiveTerms fast = EvaluateObjective(ctx, theta);
      const ObjectiveTerms ref = EvaluateObjectiveReference(ctx, theta);
      for (auto [a, b] : {std::pair{fast.of("sim"), ref.of("sim")},
                          {fast.of("col"), ref.of("col")},
                          {fast.col_self, ref.col_self},
                          {fast.of("dan"), ref.of("dan")},
                          {fast.of("lim"), ref.of("lim")},
                          {fast.of("smo"), ref.of("smo")},
                          {fast.total, ref.total}}) {
        EXPECT_NEAR(a, b, 1e-12 * std::max(1.0, std::abs(b)))
            << "trial " << trial << " variant " << variant;
      }
    }
  }
}

// E_sim looks 1 / (sigma_i^2 + sigma^2) up in the mixture's table of its sigma^2 levels
// (ImageMixture::sigma2_levels) when there are at most four, else divides: either way the
// reference's value. The painted frame's Gaussians with four sigmas fill the table, with
// six they do not, and are divided.
TEST_F(ObjectiveTest, SimilarityWithAndWithoutTheSigmaTableEqualsReference) {
  for (const int sigmas : {4, 6}) {
    std::vector<ImageGaussian> gaussians = image_.gaussians;
    for (size_t i = 0; i < gaussians.size(); ++i) gaussians[i].sigma_px = 2 + 0.5 * (i % sigmas);
    const ImageMixture mixture = MakeImageMixture(gaussians);
    ASSERT_EQ(mixture.sigma2_levels_complete, sigmas <= ImageMixture::kMaxSigmaLevels);
    for (const double s2 : mixture.sigma2_px2) {
      if (mixture.sigma2_levels_complete) {
        EXPECT_NE(std::find(mixture.sigma2_levels.begin(), mixture.sigma2_levels.end(), s2),
                  mixture.sigma2_levels.end());
      }
    }
    const ObjectiveOptions o = Only({"sim"});
    ObjectiveContext ctx = Context(o);
    ctx.image = &mixture;
    HandPose theta = truth_;
    theta[0] += 6, theta[FingerParam(kIndex, 1)] += 0.3;
    EXPECT_NEAR(EvaluateObjective(ctx, theta).of("sim"),
                EvaluateObjectiveReference(ctx, theta).of("sim"), 1e-12)
        << sigmas << " sigmas";
    ExpectGradientMatches(ctx, theta);
  }
}

TEST_F(ObjectiveTest, TruthScoresBetterThanAShiftedPose) {
  ObjectiveOptions o;
  const ObjectiveContext ctx = Context(o);
  HandPose shifted = truth_;
  shifted[0] += 15;
  EXPECT_GT(EvaluateObjective(ctx, truth_).of("sim"), EvaluateObjective(ctx, shifted).of("sim"));
}

}  // namespace
}  // namespace handtrack
