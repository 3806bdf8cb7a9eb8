// The synthetic benchmark: renderer geometry, noise, inverse kinematics, determinism.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <regex>
#include <set>
#include <sstream>

#include "datasets/depth_png.h"
#include "datasets/dexter_reader.h"
#include "datasets/label_axes.h"
#include "datasets/label_text.h"
#include "datasets/synth/ground_truth_points.h"
#include "datasets/synth/hands_overlap.h"
#include "datasets/synth/label_ik.h"
#include "datasets/synth/procedural_motion.h"
#include "datasets/synth/scene_mirror.h"
#include "datasets/synth/surface_renderer.h"
#include "datasets/synth/synth_dev.h"
#include "datasets/synth/synth_dexter.h"
#include "datasets/synth/synth_two_hands.h"
#include "datasets/synth/synth_writer.h"
#include "datasets/synth/tof_noise.h"
#include "datasets/synth/two_hand_scenes.h"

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

std::string ReadBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

SubjectHand Subject0() { return MakeSubject(SubjectMeasurementsOf(0)); }

// A random pose inside the subject's limits (away from them), with the DIP-PIP coupling and
// the small abduction the IK's priors expect.
SubjectPose RandomPose(std::mt19937& rng, const Eigen::Vector3d& turn) {
  std::uniform_real_distribution<double> unit(0, 1);
  SubjectPose pose;
  pose.camera_from_wrist = Eigen::Quaterniond(RotationFromVector(turn) * PalmTowardsCamera());
  pose.wrist_in_camera_mm =
      Eigen::Vector3d(20 * unit(rng) - 10, 60 + 20 * unit(rng), 300 + 100 * unit(rng));
  for (const SubjectDof& dof : SubjectDofs())
    DofValue(pose, dof) = dof.lo_rad + (0.2 + 0.5 * unit(rng)) * (dof.hi_rad - dof.lo_rad);
  for (int d = 1; d < kDigits; ++d) {
    pose.joint_rotvec[d][2][kFlexion] = 2.0 / 3.0 * pose.joint_rotvec[d][1][kFlexion];
    pose.joint_rotvec[d][0][kAbduction] = 0;
  }
  pose.joint_rotvec[0][0][kTwist] = 0;
  return pose;
}

LabelFrame LabelsOf(const SubjectHand& subject, const SubjectPose& pose) {
  LabelFrame labels;
  const auto points = GroundTruthPoints(subject, PoseSubjectHand(subject, pose));
  for (int i = 0; i < kNumLabelPoints; ++i) labels.point_mm[i] = points[i];
  labels.valid.fill(true);
  return labels;
}

TEST(LabelIk, RecoversPointsOfAKnownPose) {
  const SubjectHand subject = Subject0();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Vector3d turn(0.6 * unit(rng) - 0.3, 0.6 * unit(rng) - 0.3, 0.6 * unit(rng) - 0.3);
    const SubjectPose truth = RandomPose(rng, turn);
    SubjectTangent nudge;
    for (int i = 0; i < kSubjectTangentDim; ++i)
      nudge[i] = (i < 3 ? 5.0 : 0.08) * (unit(rng) - 0.5);
    const LabelIkResult fit = FitLabels(subject, LabelsOf(subject, truth), Retract(truth, nudge));
    EXPECT_LT(fit.mean_residual_mm, 1.0) << "trial " << trial;
  }
}

// The global rotation is a quaternion updated in its tangent space: the palm turned side
// on (90 deg about the camera's y axis, where ZYX Euler angles are singular) fits as well.
TEST(LabelIk, FitsAHandTurnedSideOn) {
  const SubjectHand subject = Subject0();
  std::mt19937 rng(5);
  for (double angle : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
    const SubjectPose truth = RandomPose(rng, Eigen::Vector3d(0, angle, 0));
    SubjectTangent nudge = SubjectTangent::Zero();
    nudge.segment<3>(3) = Eigen::Vector3d(0.05, -0.04, 0.03);
    const LabelIkResult fit = FitLabels(subject, LabelsOf(subject, truth), Retract(truth, nudge));
    EXPECT_LT(fit.mean_residual_mm, 1.0) << "angle " << angle;
  }
}

TEST(LabelIk, MissingMarkerIsLeftOut) {
  const SubjectHand subject = Subject0();
  SubjectPose truth;
  truth.camera_from_wrist = Eigen::Quaterniond(PalmTowardsCamera());
  truth.wrist_in_camera_mm = Eigen::Vector3d(0, 60, 350);
  LabelFrame labels = LabelsOf(subject, truth);
  labels.valid[3] = false;
  labels.point_mm[3] = Eigen::Vector3d::Constant(kMissingMarker);
  const LabelIkResult fit = FitLabels(subject, labels, std::nullopt);
  EXPECT_EQ(fit.valid_points, 5);
  EXPECT_LT(fit.mean_residual_mm, 1.0);
  EXPECT_LT(fit.surface_points[3].norm(), 1000);  // not pulled towards the marker value
}

TEST(SubjectPose, RetractByZeroIsIdentityAndLimitsClamp) {
  std::mt19937 rng(11);
  const SubjectPose pose = RandomPose(rng, Eigen::Vector3d(0.3, -1.2, 0.4));
  const SubjectPose same = Retract(pose, SubjectTangent::Zero());
  EXPECT_TRUE(same.camera_from_wrist.isApprox(pose.camera_from_wrist, 1e-12));
  EXPECT_EQ(same.wrist_in_camera_mm, pose.wrist_in_camera_mm);
  SubjectTangent far = SubjectTangent::Zero();
  far.tail<kNumSubjectDofs>().setConstant(10.0);
  const SubjectPose clamped = ClampToSubjectLimits(Retract(pose, far));
  for (const SubjectDof& dof : SubjectDofs())
    EXPECT_EQ(DofValue(clamped, dof), dof.hi_rad) << dof.name;
}

// The ground-truth fingertip lies on the digit's surface, nearer the camera than the
// end-sphere centre by the end radius, or a little more where the wider, tapered part of the
// distal capsule is in front.
TEST(GroundTruthPoints, OnTheVisibleSurfaceInFrontOfTheLandmarks) {
  const SubjectHand subject = Subject0();
  SubjectPose pose;
  pose.camera_from_wrist = Eigen::Quaterniond(PalmTowardsCamera());
  pose.wrist_in_camera_mm = Eigen::Vector3d(0, 60, 350);
  const PosedSubject posed = PoseSubjectHand(subject, pose);
  const auto points = GroundTruthPoints(subject, posed);
  const auto depth = LandmarkDepthsMm(subject);
  for (int i = 0; i < kNumLabelPoints; ++i) {
    EXPECT_GE((posed.landmark_in_camera[i] - points[i]).norm(), depth[i] - 1e-3) << i;
    EXPECT_LE((posed.landmark_in_camera[i] - points[i]).norm(), depth[i] + 1.0) << i;
    EXPECT_LT(points[i].z(), posed.landmark_in_camera[i].z()) << i;
  }
  // Rendered, the point is where the surface is.
  const SurfaceScene scene = SubjectScene(subject, posed, {0, 0, 1}, 850);
  const DepthImage image = RenderDepth(scene, Senz3dIntrinsics());
  const Eigen::Vector2d uv = *Senz3dIntrinsics().Project(points[2]);
  EXPECT_NEAR(image.at(std::lround(uv.x()), std::lround(uv.y())), points[2].z(), 3.0);
}

TEST(Subjects, DrawnFromASeededDistributionOfAdultHands) {
  const SubjectMeasurements zero = SubjectMeasurementsOf(0);
  EXPECT_EQ(zero.hand_length_mm, 166);  // the default subject of synthdexter
  std::vector<double> lengths;
  for (int k = 1; k <= 40; ++k) {
    const SubjectMeasurements m = SubjectMeasurementsOf(k);
    EXPECT_EQ(m.ToJson(), SubjectMeasurementsOf(k).ToJson()) << "subject " << k;  // deterministic
    EXPECT_GE(m.hand_length_mm, 178 * 0.88 - 1e-9);
    EXPECT_LE(m.hand_length_mm, 178 * 1.12 + 1e-9);
    EXPECT_GT(m.palm_width_mm, 0.40 * m.hand_length_mm);
    EXPECT_LT(m.palm_width_mm, 0.54 * m.hand_length_mm);
    lengths.push_back(m.hand_length_mm);
  }
  std::sort(lengths.begin(), lengths.end());
  EXPECT_GT(lengths.back() - lengths.front(), 20);  // subjects differ
  EXPECT_NE(SubjectMeasurementsOf(1).ToJson(), SubjectMeasurementsOf(2).ToJson());
}

// The benchmark's subject owes nothing to the tracker: no file of datasets/synth/ includes
// a tracker/ header other than the plain image and camera types, and the dataset stamp
// hashes no other tracker/ file.
TEST(SubjectIndependence, SynthIncludesNoTrackerHeaderButTheImageTypesAndHandSide) {
  const std::regex include_re(R"re(#include\s+"(tracker/[^"]+)")re");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(HT_SOURCE_DIR) / "datasets/synth")) {
    const std::string text = ReadBytes(entry.path());
    ++files;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), include_re);
         it != std::sregex_iterator(); ++it) {
      // The plain image and camera types, and which hand (an enum and its names).
      EXPECT_THAT((*it)[1].str(), testing::AnyOf("tracker/depth_image.h", "tracker/hand_side.h"))
          << entry.path();
    }
  }
  EXPECT_GT(files, 10);
  const std::string stamp =
      ReadBytes(std::filesystem::path(HT_SOURCE_DIR) / "scripts/make_synthetic.sh");
  const std::regex tracker_re(R"re(tracker/[A-Za-z_.*]+)re");
  for (auto it = std::sregex_iterator(stamp.begin(), stamp.end(), tracker_re);
       it != std::sregex_iterator(); ++it) {
    EXPECT_TRUE(it->str().rfind("tracker/depth_image.", 0) == 0 ||
                it->str() == "tracker/hand_side.h")
        << it->str();
  }
}

TEST(ProceduralMotion, SpeedLikeDexter1WithinLimitsAndDeterministic) {
  MotionOptions options;
  for (size_t i = 0; i < MotionThemes().size(); ++i) {
    options.theme = MotionThemes()[i];
    const SubjectHand subject = MakeSubject(SubjectMeasurementsOf(static_cast<int>(i) + 1));
    const auto poses = ProceduralMotion(subject, options, 100 + i);
    ASSERT_EQ(poses.size(), 520u);
    std::vector<std::array<Eigen::Vector3d, kNumLabelPoints>> truth;
    for (const SubjectPose& p : poses) {
      truth.push_back(GroundTruthPoints(subject, PoseSubjectHand(subject, p)));
      for (const SubjectDof& dof : SubjectDofs()) {
        ASSERT_GE(DofValue(p, dof), dof.lo_rad);
        ASSERT_LE(DofValue(p, dof), dof.hi_rad);
      }
      for (const auto& q : truth.back()) ASSERT_GT(q.z(), 150);
    }
    // The Dexter 1 figures (shared data README): median 5-14 mm per frame, p95 15-34 mm.
    const nlohmann::json speed = FingertipSpeed(truth);
    EXPECT_GE(speed["median_mm_per_frame"].get<double>(), 5) << options.theme;
    EXPECT_LE(speed["median_mm_per_frame"].get<double>(), 14) << options.theme;
    EXPECT_GE(speed["p95_mm_per_frame"].get<double>(), 15) << options.theme;
    EXPECT_LE(speed["p95_mm_per_frame"].get<double>(), 34) << options.theme;
    const auto again = ProceduralMotion(subject, options, 100 + i);
    EXPECT_TRUE(again.back().camera_from_wrist.isApprox(poses.back().camera_from_wrist, 0));
  }
  options.theme = "juggling";
  EXPECT_THROW(ProceduralMotion(Subject0(), options, 1), std::invalid_argument);
}

// The palm's frame-to-frame motion, mm: the median over the frames.
double MedianPalmStep(const std::vector<SubjectPose>& poses) {
  std::vector<double> steps;
  for (size_t f = 1; f < poses.size(); ++f)
    steps.push_back((poses[f].wrist_in_camera_mm - poses[f - 1].wrist_in_camera_mm).norm());
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

TEST(ProceduralMotion, GlobalPaceMovesTheSameWaypointsFaster) {
  const SubjectHand subject = MakeSubject(SubjectMeasurementsOf(6));
  MotionOptions options;
  const auto slow = ProceduralMotion(subject, options, 9);
  options.global_pace = 1.5;
  const auto fast = ProceduralMotion(subject, options, 9);
  ASSERT_EQ(fast.size(), slow.size());
  // The same start and articulation; the palm about 1.5 times faster.
  EXPECT_TRUE(fast[0].wrist_in_camera_mm.isApprox(slow[0].wrist_in_camera_mm, 1e-12));
  EXPECT_TRUE(fast[0].camera_from_wrist.isApprox(slow[0].camera_from_wrist, 1e-12));
  for (int d = 0; d < kDigits; ++d)
    for (int k = 0; k < kSegments; ++k)
      EXPECT_EQ(fast[300].joint_rotvec[d][k], slow[300].joint_rotvec[d][k]) << d << " " << k;
  const double ratio = MedianPalmStep(fast) / MedianPalmStep(slow);
  EXPECT_GT(ratio, 1.3);
  EXPECT_LT(ratio, 1.7);
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    options.global_pace = bad;
    EXPECT_THROW(ProceduralMotion(subject, options, 9), std::invalid_argument) << bad;
  }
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

  options.out_dir = tmp / "d";
  options.seed = 1;
  options.subject = 3;  // another hand on the same motion
  GenerateSynthDexter(options);
  EXPECT_NE(ReadBytes(tmp / "a/pinch/annotations/Pos3D.txt"),
            ReadBytes(tmp / "d/pinch/annotations/Pos3D.txt"));
  const auto info = nlohmann::json::parse(ReadBytes(tmp / "d/synth_info.json"));
  EXPECT_EQ(info["role"], "test");
  EXPECT_EQ(info["subjects"]["3"], SubjectMeasurementsOf(3).ToJson());

  const Sequence seq = ReadSequence(tmp / "a", "pinch");
  EXPECT_EQ(seq.depth_files.size(), 6u);
  EXPECT_EQ(seq.axis_check.chosen, LabelAxes::kAsIs);
  EXPECT_GE(seq.axis_check.agree_fraction[0], 0.95);
  std::filesystem::remove_all(tmp);
}

TEST(SynthDev, SixSequencesOfSubjectsOneToSixMarkedDevelopment) {
  const auto tmp = std::filesystem::temp_directory_path() / "ht_synth_dev";
  std::filesystem::remove_all(tmp);
  SynthDevOptions options;
  options.out_dir = tmp;
  options.max_frames = 3;
  EXPECT_EQ(GenerateSynthDev(options), 18);
  const auto info = nlohmann::json::parse(ReadBytes(tmp / "synth_info.json"));
  EXPECT_EQ(info["role"], "development");
  EXPECT_EQ(info["sequences"].size(), 6u);
  std::set<int> subjects;
  for (const auto& [name, seq] : info["sequences"].items()) {
    subjects.insert(seq["subject"].get<int>());
    EXPECT_EQ(ReadSequence(tmp, name).depth_files.size(), 3u) << name;
  }
  EXPECT_EQ(subjects.size(), 6u);
  EXPECT_EQ(subjects.count(0), 0u);  // never synthdexter's subject
  std::filesystem::remove_all(tmp);
}

// ---------------------------------------------------------------- left hands, two hands

SurfaceScene PosedScene(const SubjectHand& subject, const SubjectPose& pose) {
  return SubjectScene(subject, PoseSubjectHand(subject, pose), Eigen::Vector3d(0.08, -0.05, 1),
                      850);
}

TEST(SceneMirror, MirroredSceneMeetsTheMirroredRayAtTheSameDistance) {
  std::mt19937 rng(11);
  const SubjectHand subject = Subject0();
  const SurfaceScene scene = PosedScene(subject, RandomPose(rng, {0.3, -0.4, 0.2}));
  const SurfaceScene mirrored = MirrorX(scene);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  int hand_hits = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), 1).normalized();
    const double t = CastRay(scene, dir);
    ASSERT_EQ(CastRay(mirrored, MirrorX(dir)), t) << dir.transpose();  // exact: no rounding
    hand_hits += t > 0 && t < 800;
  }
  EXPECT_GT(hand_hits, 500);
  // A whole frame: pixel u of the original is pixel 2 cx - u of the mirror (cx = 160).
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const DepthImage original = RenderDepth(scene, camera);
  const DepthImage left = RenderDepth(mirrored, camera);
  for (int v = 0; v < camera.height; ++v) {
    for (int x = 1; x < camera.width; ++x) {
      ASSERT_EQ(left.at(camera.width - x, v), original.at(x, v)) << x << "," << v;
    }
  }
  // Not the same image: the mirror is a left hand, not the right one again.
  EXPECT_NE(left.depth_mm, original.depth_mm);
}

TEST(SurfaceRenderer, RenderPrimitivesIsRenderDepthWithoutTheWall) {
  std::mt19937 rng(5);
  const SubjectHand subject = Subject0();
  const CameraIntrinsics camera = Senz3dIntrinsics();
  for (const Eigen::Vector3d& wrist : {Eigen::Vector3d(0, 60, 350), Eigen::Vector3d(-190, 40, 300),
                                       Eigen::Vector3d(150, -90, 250)}) {
    SubjectPose pose = RandomPose(rng, {0.2, 0.5, -0.3});
    pose.wrist_in_camera_mm = wrist;  // near the image's edges too
    SurfaceScene scene = PosedScene(subject, pose);
    const DepthImage fast = RenderPrimitives(scene, camera);
    scene.wall_offset_mm = 1e9;
    const DepthImage all = RenderDepth(scene, camera);
    EXPECT_EQ(fast.depth_mm, all.depth_mm) << wrist.transpose();
    EXPECT_GT(
        std::count_if(all.depth_mm.begin(), all.depth_mm.end(), [](float d) { return d > 0; }),
        500);
  }
}

TEST(HandsOverlap, CountsPixelsNearBothSilhouettes) {
  auto box = [](int u0, int u1) {
    DepthImage d(40, 10);
    for (int v = 2; v < 8; ++v)
      for (int u = u0; u <= u1; ++u) d.at(u, v) = 400;
    return d;
  };
  // 4 empty columns between them: apart; 3: within 4 px, one column of 10 rows counts.
  EXPECT_EQ(HandsOverlapPx(box(0, 10), box(15, 25)), 0);
  EXPECT_EQ(HandsOverlapPx(box(0, 10), box(14, 25)), 10);
  // Overlapping by 5 columns: those and the 2-px margins on each side, 9 columns of 10 rows.
  EXPECT_EQ(HandsOverlapPx(box(0, 10), box(6, 25)), 90);
  EXPECT_EQ(HandsOverlapPx(box(0, 10), box(6, 25)), HandsOverlapPx(box(6, 25), box(0, 10)));
  EXPECT_THROW(HandsOverlapPx(box(0, 1), DepthImage(3, 3)), std::invalid_argument);
}

TEST(SynthWriter, RejectsTwoHandsOfOneSideAndMismatchedCounts) {
  const SubjectHand subject = Subject0();
  SyntheticSequence s;
  s.name = "bad";
  EXPECT_THROW(WriteSyntheticSequence("/nonexistent", s, {}, 1, 0, 1), std::invalid_argument);
  s.hands = {{HandSide::kLeft, subject, {SubjectPose()}},
             {HandSide::kLeft, subject, {SubjectPose()}}};
  EXPECT_THROW(WriteSyntheticSequence("/nonexistent", s, {}, 1, 0, 1), std::invalid_argument);
  s.hands[1].side = HandSide::kRight;
  s.hands[1].poses.push_back(SubjectPose());
  EXPECT_THROW(WriteSyntheticSequence("/nonexistent", s, {}, 1, 0, 1), std::invalid_argument);
}

TEST(SynthDexter, MirroredIsALeftHandInItsOwnFolderWithXNegated) {
  const auto tmp = std::filesystem::temp_directory_path() / "ht_synth_mirror";
  std::filesystem::remove_all(tmp);
  SynthOptions options;
  options.annotations_dir = std::filesystem::path(HT_SOURCE_DIR) / "datasets/dexter1_annotations";
  options.sequences = {"pinch"};
  options.max_frames = 4;
  options.out_dir = tmp / "right";
  GenerateSynthDexter(options);
  options.out_dir = tmp / "left";
  options.side = HandSide::kLeft;
  GenerateSynthDexter(options);

  EXPECT_FALSE(std::filesystem::exists(tmp / "left/pinch/annotations/Pos3D.txt"));
  EXPECT_FALSE(std::filesystem::exists(tmp / "right/pinch/annotations/left"));
  const auto right = ReadPos3D(tmp / "right/pinch/annotations/Pos3D.txt");
  const auto left = ReadPos3D(tmp / "left/pinch/annotations/left/Pos3D.txt");
  const auto right_2d = ReadPos2D(tmp / "right/pinch/annotations/Pos2D.txt");
  const auto left_2d = ReadPos2D(tmp / "left/pinch/annotations/left/Pos2D.txt");
  ASSERT_EQ(left.size(), 4u);
  ASSERT_EQ(right.size(), 4u);
  const CameraIntrinsics camera = Senz3dIntrinsics();
  for (size_t f = 0; f < 4; ++f) {
    for (int i = 0; i < kNumLabelPoints; ++i) {
      EXPECT_NEAR(left[f].point_mm[i].x(), -right[f].point_mm[i].x(), 1e-3);
      EXPECT_NEAR(left[f].point_mm[i].y(), right[f].point_mm[i].y(), 1e-3);
      EXPECT_NEAR(left[f].point_mm[i].z(), right[f].point_mm[i].z(), 1e-3);
      // Re-projected: u mirrored about cx.
      EXPECT_NEAR(left_2d[f].uv[i].x(), 2 * camera.cx - right_2d[f].uv[i].x(), 1e-2);
      EXPECT_NEAR(left_2d[f].uv[i].y(), right_2d[f].uv[i].y(), 1e-2);
    }
  }
  const Sequence seq = ReadSequence(tmp / "left", "pinch");
  ASSERT_EQ(seq.hands.size(), 1u);
  EXPECT_EQ(seq.hands[0].side, HandSide::kLeft);
  EXPECT_EQ(seq.axis_check.chosen, LabelAxes::kAsIs);
  EXPECT_GE(seq.axis_check.agree_fraction[0], 0.95);
  EXPECT_EQ(nlohmann::json::parse(ReadBytes(tmp / "left/synth_info.json"))["side"], "left");
  EXPECT_FALSE(nlohmann::json::parse(ReadBytes(tmp / "right/synth_info.json")).contains("side"));
  std::filesystem::remove_all(tmp);
}

TEST(SynthDev, MirroredIsALeftHand) {
  const auto tmp = std::filesystem::temp_directory_path() / "ht_synth_dev_mirror";
  std::filesystem::remove_all(tmp);
  SynthDevOptions options;
  options.out_dir = tmp;
  options.max_frames = 2;
  options.side = HandSide::kLeft;
  GenerateSynthDev(options);
  const auto info = nlohmann::json::parse(ReadBytes(tmp / "synth_info.json"));
  EXPECT_EQ(info["side"], "left");
  for (const auto& [name, seq] : info["sequences"].items()) {
    const Sequence read = ReadSequence(tmp, name);
    ASSERT_EQ(read.hands.size(), 1u) << name;
    EXPECT_EQ(read.hands[0].side, HandSide::kLeft) << name;
    EXPECT_TRUE(read.warnings.empty()) << name;
  }
  std::filesystem::remove_all(tmp);
}

TEST(SynthTwoHands, FourSequencesOfTwoSubjectsWithBothHandsAndOverlapCounts) {
  const auto tmp = std::filesystem::temp_directory_path() / "ht_synth_two_hands";
  std::filesystem::remove_all(tmp);
  SynthTwoHandsOptions options;
  options.annotations_dir = std::filesystem::path(HT_SOURCE_DIR) / "datasets/dexter1_annotations";
  options.out_dir = tmp;
  options.max_frames = 12;  // the scripted paths still run their whole course
  const auto reports = GenerateSynthTwoHands(options);
  ASSERT_EQ(reports.size(), 4u);
  const auto info = nlohmann::json::parse(ReadBytes(tmp / "synth_info.json"));
  EXPECT_EQ(info["sides"]["left"], kTwoHandsLeftSubject);
  EXPECT_EQ(info["sides"]["right"], kTwoHandsRightSubject);
  EXPECT_EQ(info["subjects"].size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(tmp / "contact_sheet.png"));
  std::set<std::string> dexter_sequences;
  for (const auto& r : reports) {
    SCOPED_TRACE(r.name);
    const Sequence seq = ReadSequence(tmp, r.name);
    EXPECT_TRUE(seq.warnings.empty());
    ASSERT_EQ(seq.hands.size(), 2u);
    EXPECT_EQ(seq.hands[0].side, HandSide::kRight);
    EXPECT_EQ(seq.hands[1].side, HandSide::kLeft);
    ASSERT_EQ(seq.hands[0].frames.size(), 12u);
    ASSERT_EQ(seq.hands[1].frames.size(), 12u);
    ASSERT_EQ(seq.hands_overlap_px.size(), 12u);
    EXPECT_EQ(seq.axis_check.chosen, LabelAxes::kAsIs);
    EXPECT_TRUE(seq.axis_check.agrees);
    // The right hand on the image's left, the left hand on its right, at the start.
    EXPECT_LT(seq.hands[0].frames[0].point_mm[kPalmPoint].x(), -50);
    EXPECT_GT(seq.hands[1].frames[0].point_mm[kPalmPoint].x(), 50);
    int overlapping = 0;
    for (int px : seq.hands_overlap_px) overlapping += px > 0;
    EXPECT_EQ(overlapping, r.frames_overlapping);
    EXPECT_EQ(r.frames_with_label_outside_image, 0);
    EXPECT_GE(r.min_label_depth_mm, 240);
    EXPECT_LE(r.max_label_depth_mm, 560);
    if (r.name == "sidebyside") {
      EXPECT_EQ(overlapping, 0);
    } else {
      EXPECT_GT(overlapping, 0);  // they come together, cross or touch
    }
    const auto& hands = info["sequences"][r.name]["hands"];
    EXPECT_NE(hands["left"]["dexter1_sequence"], hands["right"]["dexter1_sequence"]);
    dexter_sequences.insert(hands["left"]["dexter1_sequence"].get<std::string>());
    dexter_sequences.insert(hands["right"]["dexter1_sequence"].get<std::string>());
  }
  EXPECT_GE(dexter_sequences.size(), 6u);
  EXPECT_EQ(info["sequences"]["ball"]["ball"]["diameter_mm"], 68);
  std::filesystem::remove_all(tmp);
}

TEST(SynthTwoHandsDev, FourSequencesOfDevelopmentSubjectsInProceduralMotion) {
  const auto tmp = std::filesystem::temp_directory_path() / "ht_synth_two_hands_dev";
  std::filesystem::remove_all(tmp);
  SynthTwoHandsOptions options;
  options.dev = true;
  options.out_dir = tmp;
  options.max_frames = 12;  // the scripted paths still run their whole course
  const auto reports = GenerateSynthTwoHands(options);
  ASSERT_EQ(reports.size(), 4u);
  const auto info = nlohmann::json::parse(ReadBytes(tmp / "synth_info.json"));
  EXPECT_EQ(info["dataset"], "synthtwohands_dev");
  EXPECT_EQ(info["role"], "development");
  // synthdev's subjects (1-6), neither the two-hand test set's nor synthdexter's.
  EXPECT_EQ(info["sides"]["left"], kTwoHandsDevLeftSubject);
  EXPECT_EQ(info["sides"]["right"], kTwoHandsDevRightSubject);
  for (int k : {kTwoHandsDevLeftSubject, kTwoHandsDevRightSubject}) {
    EXPECT_GE(k, 1);
    EXPECT_LE(k, 6);
  }
  EXPECT_EQ(info["subjects"][std::to_string(kTwoHandsDevRightSubject)],
            SubjectMeasurementsOf(kTwoHandsDevRightSubject).ToJson());
  // The test set's scenes, not its bytes: other paths, motion, walls and noise.
  const auto test_tmp = tmp / "test";
  SynthTwoHandsOptions test_options;
  test_options.annotations_dir =
      std::filesystem::path(HT_SOURCE_DIR) / "datasets/dexter1_annotations";
  test_options.out_dir = test_tmp;
  test_options.max_frames = 2;
  const auto test_reports = GenerateSynthTwoHands(test_options);
  ASSERT_EQ(test_reports.size(), reports.size());
  for (size_t s = 0; s < reports.size(); ++s) {
    SCOPED_TRACE(reports[s].name);
    EXPECT_EQ(reports[s].name, test_reports[s].name);
    const Sequence seq = ReadSequence(tmp, reports[s].name);
    EXPECT_TRUE(seq.warnings.empty());
    ASSERT_EQ(seq.hands.size(), 2u);
    EXPECT_EQ(seq.hands[0].side, HandSide::kRight);
    EXPECT_EQ(seq.hands[1].side, HandSide::kLeft);
    ASSERT_EQ(seq.hands_overlap_px.size(), 12u);
    EXPECT_TRUE(seq.axis_check.agrees);
    EXPECT_LT(seq.hands[0].frames[0].point_mm[kPalmPoint].x(), -50);
    EXPECT_GT(seq.hands[1].frames[0].point_mm[kPalmPoint].x(), 50);
    EXPECT_EQ(reports[s].frames_with_label_outside_image, 0);
    if (reports[s].name == "sidebyside") {
      EXPECT_EQ(reports[s].frames_overlapping, 0);
    } else {
      EXPECT_GT(reports[s].frames_overlapping, 0);
    }
    const auto& hands = info["sequences"][reports[s].name]["hands"];
    EXPECT_FALSE(hands["left"].contains("dexter1_sequence"));
    EXPECT_TRUE(hands["right"].contains("theme"));
    const std::string depth = reports[s].name + "/tof/depth/depth_00000.png";
    EXPECT_NE(ReadBytes(tmp / depth), ReadBytes(test_tmp / depth));
  }
  EXPECT_EQ(info["sequences"]["ball"]["ball"]["held_by"], "right");
  std::filesystem::remove_all(tmp);
}

// Grown by `margin` px (Chebyshev): the pixels a removed primitive can reach, itself and
// through the noise's flying pixels (4-neighbours).
std::vector<uint8_t> GrownSilhouette(const DepthImage& d, int margin) {
  std::vector<uint8_t> out(d.depth_mm.size(), 0);
  for (int v = 0; v < d.height; ++v) {
    for (int u = 0; u < d.width; ++u) {
      if (d.at(u, v) <= 0) continue;
      for (int y = std::max(0, v - margin); y <= std::min(d.height - 1, v + margin); ++y)
        for (int x = std::max(0, u - margin); x <= std::min(d.width - 1, u + margin); ++x)
          out[static_cast<size_t>(y) * d.width + x] = 1;
    }
  }
  return out;
}

// Each hand alone is its two-hand scene with the other hand removed: outside the removed
// hand's silhouette (forearm and, for the right hand, the ball included) grown by 3 px an
// alone frame is the two-hand frame exactly (the same noise stream; next to the silhouette,
// 1 px, the noise's flying pixels see the removed hand's edge), and its labels are
// that hand's of the two-hand sequence, byte for byte (a left hand's in annotations/left/,
// a right hand's in Dexter 1's annotations/).
TEST(SynthTwoHandsAlone, AwayFromTheRemovedHandTheFrameIsTheTwoHandFrame) {
  const auto tmp = std::filesystem::temp_directory_path() / "ht_synth_two_hands_alone";
  const CameraIntrinsics camera = Senz3dIntrinsics();
  for (const bool dev : {true, false}) {
    SCOPED_TRACE(dev ? "synthtwohands_dev" : "synthtwohands");
    std::filesystem::remove_all(tmp);
    SynthTwoHandsOptions options;
    options.annotations_dir = std::filesystem::path(HT_SOURCE_DIR) / "datasets/dexter1_annotations";
    options.dev = dev;
    options.max_frames = dev ? 5 : 3;
    options.out_dir = tmp / "two";
    GenerateSynthTwoHands(options);
    options.alone = true;
    options.out_dir = tmp / "alone";
    const auto reports = GenerateSynthTwoHands(options);
    ASSERT_EQ(reports.size(), 8u);
    const auto info = nlohmann::json::parse(ReadBytes(tmp / "alone/synth_info.json"));
    EXPECT_EQ(info["dataset"], dev ? "synthtwohands_dev_alone" : "synthtwohands_alone");
    EXPECT_EQ(info["role"], dev ? "development" : "test");
    EXPECT_EQ(info["sequences"].size(), 8u);

    const TwoHandSet set = SynthTwoHandsSet(options);  // the scenes again, for the silhouettes
    for (size_t s = 0; s < set.scenes.size(); ++s) {
      const SyntheticSequence two = TwoHandSequence(set, s);
      for (const SyntheticSequence& alone : AloneSequences(two)) {
        SCOPED_TRACE(alone.name);
        ASSERT_EQ(alone.hands.size(), 1u);
        const HandSide side = alone.hands[0].side;
        EXPECT_EQ(alone.name, two.name + "_" + std::string(HandSideName(side)));
        const std::string side_name(HandSideName(side));
        EXPECT_EQ(info["sequences"][alone.name]["side"], side_name);
        EXPECT_EQ(info["sequences"][alone.name]["two_hand_sequence"], two.name);
        const auto two_labels = tmp / "two" / two.name / "annotations" / side_name;
        const auto alone_labels = side == HandSide::kRight
                                      ? tmp / "alone" / alone.name / "annotations"
                                      : tmp / "alone" / alone.name / "annotations/left";
        for (const char* file : {"Pos3D.txt", "Pos2D.txt"}) {
          EXPECT_EQ(ReadBytes(alone_labels / file), ReadBytes(two_labels / file)) << file;
        }
        const Sequence read = ReadSequence(tmp / "alone", alone.name);
        ASSERT_EQ(read.hands.size(), 1u);
        EXPECT_EQ(read.hands[0].side, side);
        EXPECT_TRUE(read.warnings.empty());
        EXPECT_TRUE(read.hands_overlap_px.empty());

        const SyntheticHand& removed = two.hands[side == HandSide::kRight ? 0 : 1];
        ASSERT_NE(removed.side, side);
        const size_t frames = two.hands[0].poses.size();
        ASSERT_EQ(read.depth_files.size(), frames);
        for (size_t f = 0; f < frames; ++f) {
          SurfaceScene scene =
              SubjectScene(removed.subject, PoseSubjectHand(removed.subject, removed.poses[f]),
                           two.wall_normal.normalized(), 0);
          if (removed.side == HandSide::kLeft) scene = MirrorX(scene);
          if (removed.side == HandSide::kRight && !two.objects.empty()) {
            for (const TaperedCapsule& c : two.objects[f]) scene.capsules.push_back(c);
          }
          const std::vector<uint8_t> near_removed =
              GrownSilhouette(RenderPrimitives(scene, camera), 3);
          char png[48];
          std::snprintf(png, sizeof png, "tof/depth/depth_%05zu.png", f);
          const DepthImage with_both = ReadDepthPng(tmp / "two" / two.name / png, camera);
          const DepthImage with_one = ReadDepthPng(tmp / "alone" / alone.name / png, camera);
          int compared = 0, differing = 0, differing_near = 0;
          for (size_t i = 0; i < with_both.depth_mm.size(); ++i) {
            const bool same = with_both.depth_mm[i] == with_one.depth_mm[i];
            if (near_removed[i]) {
              differing_near += !same;
              continue;
            }
            ++compared;
            differing += !same;
          }
          EXPECT_EQ(differing, 0) << "frame " << f;
          EXPECT_GT(compared, camera.width * camera.height / 2) << "frame " << f;
          EXPECT_GT(differing_near, 100) << "frame " << f;  // the other hand is gone
        }
      }
    }
  }
  std::filesystem::remove_all(tmp);
}

}  // namespace
}  // namespace handtrack::datasets
