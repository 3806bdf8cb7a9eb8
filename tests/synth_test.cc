// The synthetic benchmark: renderer geometry, noise, inverse kinematics, determinism.
#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sstream>

#include "datasets/depth_png.h"
#include "datasets/dexter_reader.h"
#include "datasets/label_axes.h"
#include "datasets/label_text.h"
#include "datasets/synth/label_ik.h"
#include "datasets/synth/surface_renderer.h"
#include "datasets/synth/synth_dexter.h"
#include "datasets/synth/tof_noise.h"

namespace handtrack::datasets {
namespace {

double SegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

TEST(SurfaceRenderer, SphereRendersToItsAnalyticDepth) {
  const Eigen::Vector3d centre(12, -7, 320);
  const double radius = 35;
  SurfaceScene scene;
  scene.capsules.push_back({centre, centre, radius, radius});
  scene.wall_offset_mm = 2000;
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const DepthImage depth = RenderDepth(scene, camera);
  int hits = 0;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d dir = camera.Unproject(u, v, 1).normalized();
      const double b = dir.dot(centre), disc = b * b - (centre.squaredNorm() - radius * radius);
      if (disc < 1e-3 * radius) continue;  // skip grazing rays, where tracing stops short
      const double z = (b - std::sqrt(disc)) * dir.z();
      ASSERT_NEAR(depth.at(u, v), z, 0.01) << "pixel " << u << "," << v;
      ++hits;
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(SurfaceRenderer, WallBehindEverything) {
  SurfaceScene scene;
  scene.wall_offset_mm = 850;
  const DepthImage depth = RenderDepth(scene, Senz3dIntrinsics());
  EXPECT_NEAR(depth.at(160, 120), 850, 1e-3);
}

TEST(TaperedCapsule, EqualRadiiIsDistanceToSegmentMinusRadius) {
  const TaperedCapsule c{{0, 0, 0}, {0, -40, 10}, 8, 8};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-60, 60);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    EXPECT_NEAR(c.SignedDistance(p), SegmentDistance(p, c.a, c.b) - 8, 1e-9);
  }
}

TEST(TaperedCapsule, EndCapsAndConeAreOnTheSurface) {
  const TaperedCapsule c{{0, 0, 0}, {0, -40, 0}, 10, 6};
  EXPECT_NEAR(c.SignedDistance({0, 10, 0}), 0, 1e-9);   // far side of the big sphere
  EXPECT_NEAR(c.SignedDistance({0, -46, 0}), 0, 1e-9);  // tip of the small sphere
  // The cone is tangent to both spheres: the surface passes within their radii.
  EXPECT_LT(c.SignedDistance({8, -20, 0}), 0);
  EXPECT_GT(c.SignedDistance({9, -20, 0}), 0);
  // Exactly 5 mm outside the middle of the tangent cone, along its outward normal. The
  // axis runs along -y here; the normal leans towards the small end by the half-angle.
  const double sin_t = 4.0 / 40.0, cos_t = std::sqrt(1 - sin_t * sin_t);
  const Eigen::Vector3d normal(cos_t, -sin_t, 0);
  const Eigen::Vector3d tangent_a = 10 * normal;
  const Eigen::Vector3d tangent_b = Eigen::Vector3d(0, -40, 0) + 6 * normal;
  EXPECT_NEAR(c.SignedDistance(0.5 * (tangent_a + tangent_b) + 5 * normal), 5, 1e-9);
}

TEST(TofNoise, SameSeedSameBytesOtherSeedOtherBytes) {
  DepthImage clean(40, 30);
  for (int v = 0; v < 30; ++v)
    for (int u = 0; u < 40; ++u) clean.at(u, v) = u < 20 ? 300.f : 800.f;
  const TofNoiseOptions options;
  EXPECT_EQ(ApplyTofNoise(clean, options, 5), ApplyTofNoise(clean, options, 5));
  EXPECT_NE(ApplyTofNoise(clean, options, 5), ApplyTofNoise(clean, options, 6));
}

TEST(TofNoise, NoiseLevelAndDropoutsAsSpecified) {
  DepthImage clean(320, 240);
  std::fill(clean.depth_mm.begin(), clean.depth_mm.end(), 600.f);
  const std::vector<uint16_t> raw = ApplyTofNoise(clean, TofNoiseOptions{}, 1);
  double sum = 0, sum_sq = 0;
  int valid = 0;
  for (uint16_t r : raw) {
    if (r >= kNoDepth) continue;
    sum += r, sum_sq += double(r) * r, ++valid;
  }
  const double mean = sum / valid, sd = std::sqrt(sum_sq / valid - mean * mean);
  EXPECT_NEAR(mean, 600, 0.1);
  EXPECT_NEAR(sd, std::sqrt(4.8 * 4.8 + 1.0 / 12), 0.2);  // 1.2 mm * (600/300)^2, plus rounding
  EXPECT_NEAR(1.0 - double(valid) / raw.size(), 0.01, 0.002);
}

TEST(LabelIk, RecoversPointsOfAKnownPose) {
  const SubjectHand subject = BenchmarkSubject();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  const auto& limits = JointLimits();
  for (int trial = 0; trial < 10; ++trial) {
    HandPose truth = HandPose::Zero();
    truth.head<3>() =
        Eigen::Vector3d(20 * unit(rng) - 10, 20 * unit(rng) - 10, 300 + 100 * unit(rng));
    for (int p = 3; p < 6; ++p) truth[p] = 0.6 * unit(rng) - 0.3;
    for (int p = kNumGlobalParams; p < kNumPoseParams; ++p) {
      // Inside the limits, away from them, with the coupling the IK prior expects.
      truth[p] = limits[p].lo_rad + (0.2 + 0.5 * unit(rng)) * (limits[p].hi_rad - limits[p].lo_rad);
    }
    for (int f = kIndex; f <= kLittle; ++f) {
      truth[FingerParam(f, 3)] = 0.7 * truth[FingerParam(f, 2)];
      truth[FingerParam(f, 0)] = 0;
    }
    LabelFrame labels;
    labels.point_mm = SurfacePoints(subject, ForwardKinematics(subject.skeleton, truth));
    labels.valid.fill(true);
    HandPose start = truth;
    for (int p = 0; p < kNumPoseParams; ++p) start[p] += (p < 3 ? 5.0 : 0.08) * (unit(rng) - 0.5);
    const LabelIkResult fit = FitLabels(subject, labels, start);
    EXPECT_LT(fit.mean_residual_mm, 1.0) << "trial " << trial;
  }
}

TEST(LabelIk, MissingMarkerIsLeftOut) {
  const SubjectHand subject = BenchmarkSubject();
  HandPose truth = HandPose::Zero();
  truth.head<3>() = Eigen::Vector3d(0, 0, 350);
  LabelFrame labels;
  labels.point_mm = SurfacePoints(subject, ForwardKinematics(subject.skeleton, truth));
  labels.valid.fill(true);
  labels.valid[kRing] = false;
  labels.point_mm[kRing] = Eigen::Vector3d::Constant(kMissingMarker);
  const LabelIkResult fit = FitLabels(subject, labels, std::nullopt);
  EXPECT_EQ(fit.valid_points, 5);
  EXPECT_LT(fit.mean_residual_mm, 1.0);
  EXPECT_LT(fit.surface_points[kRing].norm(), 1000);  // not pulled towards the marker value
}

std::string ReadBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SynthDexter, SameSeedGivesIdenticalBytesAndReaderPicksAsIs) {
  const auto tmp = std::filesystem::temp_directory_path() / "ht_synth_determinism";
  std::filesystem::remove_all(tmp);
  SynthOptions options;
  options.annotations_dir = std::filesystem::path(HT_SOURCE_DIR) / "datasets/dexter1_annotations";
  options.sequences = {"pinch"};
  options.max_frames = 6;
  options.out_dir = tmp / "a";
  GenerateSynthDexter(options);
  options.out_dir = tmp / "b";
  options.threads = 1;  // threading must not change the bytes
  GenerateSynthDexter(options);
  options.out_dir = tmp / "c";
  options.seed = 2;
  GenerateSynthDexter(options);
  for (const char* rel : {"pinch/tof/depth/depth_00003.png", "pinch/annotations/Pos3D.txt",
                          "pinch/annotations/Pos2D.txt", "camera.json"}) {
    EXPECT_EQ(ReadBytes(tmp / "a" / rel), ReadBytes(tmp / "b" / rel)) << rel;
  }
  EXPECT_NE(ReadBytes(tmp / "a/pinch/tof/depth/depth_00003.png"),
            ReadBytes(tmp / "c/pinch/tof/depth/depth_00003.png"));

  const Sequence seq = ReadSequence(tmp / "a", "pinch");
  EXPECT_EQ(seq.depth_files.size(), 6u);
  EXPECT_EQ(seq.axis_check.chosen, LabelAxes::kAsIs);
  EXPECT_GE(seq.axis_check.agree_fraction[0], 0.95);
  std::filesystem::remove_all(tmp);
}

}  // namespace
}  // namespace handtrack::datasets
