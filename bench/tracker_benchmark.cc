// Speed of the tracker's stages on a realistic frame: the benchmark subject rendered with
// time-of-flight noise (seeded), 320x240. Accuracy is measured by `handtrack eval`, not here.
#include <benchmark/benchmark.h>

#include "datasets/depth_png.h"
#include "datasets/synth/scene_mirror.h"
#include "datasets/synth/surface_renderer.h"
#include "datasets/synth/tof_noise.h"
#include "tracker/hand_blob.h"
#include "tracker/silhouette.h"
#include "tracker/tip_extrema.h"
#include "tracker/tracker.h"
#include "tracker/two_hand_tracker.h"

namespace handtrack {
namespace {

// An open hand at 330 mm, fingers a little flexed, turned slightly: the benchmark
// subject's own pose (datasets/synth/subject_pose.h), palm towards the camera.
datasets::SubjectPose BenchPose(double phase) {
  datasets::SubjectPose pose;
  pose.camera_from_wrist =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.1 + 0.05 * phase, Eigen::Vector3d::UnitZ()) *
                         datasets::PalmTowardsCamera());
  pose.wrist_in_camera_mm = Eigen::Vector3d(10 + 5 * phase, 60, 330);
  for (int d = 1; d < datasets::kDigits; ++d) {
    pose.joint_rotvec[d][0][datasets::kFlexion] = 0.2 + 0.1 * phase;
    pose.joint_rotvec[d][1][datasets::kFlexion] = 0.3;
  }
  pose.joint_rotvec[0][0][datasets::kAbduction] = 0.3;
  return pose;
}

// The Senz3D camera at `scale` times its resolution (2: 640x480).
CameraIntrinsics ScaledCamera(int scale) {
  CameraIntrinsics c = Senz3dIntrinsics();
  c.width *= scale, c.height *= scale, c.fx *= scale, c.fy *= scale, c.cx *= scale, c.cy *= scale;
  return c;
}

// A scene rendered with time-of-flight noise (seeded), no depth = 0.
DepthImage NoisyDepth(const datasets::SurfaceScene& scene, const CameraIntrinsics& camera,
                      uint64_t seed) {
  const std::vector<uint16_t> raw = datasets::ApplyTofNoise(datasets::RenderDepth(scene, camera),
                                                            datasets::TofNoiseOptions{}, seed);
  DepthImage depth(camera.width, camera.height);
  for (size_t i = 0; i < raw.size(); ++i)
    depth.depth_mm[i] = raw[i] < datasets::kNoDepth ? raw[i] : 0.f;
  return depth;
}

DepthImage NoisyFrame(double phase, uint64_t seed,
                      const CameraIntrinsics& camera = Senz3dIntrinsics()) {
  const datasets::SubjectHand subject = datasets::MakeSubject(datasets::SubjectMeasurementsOf(0));
  const datasets::SurfaceScene scene = datasets::SubjectScene(
      subject, datasets::PoseSubjectHand(subject, BenchPose(phase)), {0.08, -0.05, 1.0}, 850);
  return NoisyDepth(scene, camera, seed);
}

// One frame's objective, as the tracker sees it after the first frame.
struct Scene {
  CameraIntrinsics camera = Senz3dIntrinsics();
  TrackerConfig config;
  HandModel model = MakeHandModel();
  ImageMixture image;
  HandPose theta;
  double self_overlap = 0;

  Scene() {
    image = BuildImageMixture(FilterDepth(NoisyFrame(0, 1), config.preprocess), camera,
                              config.preprocess);
    self_overlap = ModelSelfOverlap(model, config.objective.collision_sigma_scale);
    // The tracker's own pose on this frame, so that the objective is timed where it is used.
    Tracker tracker(camera, config);
    theta = tracker.Step(NoisyFrame(0, 1)).theta;
  }
  ObjectiveContext Context(const ObjectiveOptions& options) const {
    return {&image, &camera, &model, &options, self_overlap, theta, theta};
  }
};

const Scene& TheScene() {
  static const Scene scene;  // built once: benchmarks only read it
  return scene;
}

void Counters(benchmark::State& state, const Scene& s) {
  state.counters["image_gaussians"] = static_cast<double>(s.image.gaussians.size());
  state.counters["model_gaussians"] = static_cast<double>(s.model.gaussians.size());
  state.counters["pairs"] =
      static_cast<double>(s.image.gaussians.size() * s.model.gaussians.size());
}

void BM_Preprocess(benchmark::State& state) {
  const DepthImage depth = NoisyFrame(0, 1);
  const PreprocessOptions options;
  const CameraIntrinsics camera = Senz3dIntrinsics();
  size_t n = 0;
  for (auto _ : state) {
    const ImageMixture m = BuildImageMixture(FilterDepth(depth, options), camera, options);
    n = m.gaussians.size();
    benchmark::DoNotOptimize(m.self_overlap);
  }
  state.counters["image_gaussians"] = static_cast<double>(n);
}
BENCHMARK(BM_Preprocess)->Unit(benchmark::kMicrosecond);

// E_tip's fingertip candidates (tip_extrema.h) on the scene's mixture, from its palm.
void BM_GeodesicExtrema(benchmark::State& state) {
  const Scene& s = TheScene();
  const Eigen::Isometry3d palm =
      ForwardKinematics(s.model.shape, s.theta).camera_from_bone[kPalmBone];
  const ObjectiveOptions tip;  // its defaults
  size_t found = 0;
  for (auto _ : state) {
    const std::vector<TipExtremum> e =
        GeodesicExtrema(s.image, palm * PalmCentreInHand(s.model), -palm.linear().col(1),
                        tip.tip_candidates, tip.tip_min_geodesic_mm);
    found = e.size();
    benchmark::DoNotOptimize(e.data());
  }
  state.counters["extrema"] = static_cast<double>(found);
  Counters(state, s);
}
BENCHMARK(BM_GeodesicExtrema)->Unit(benchmark::kMicrosecond);

// Only term `index` of kEnergyTerms switched on.
ObjectiveOptions OnlyTerm(size_t index) {
  ObjectiveOptions o;
  for (size_t i = 0; i < kNumEnergyTerms; ++i) o.terms[i].on = i == index;
  return o;
}

void BM_SimValue(benchmark::State& state) {
  const Scene& s = TheScene();
  const ObjectiveOptions o = OnlyTerm(kSimTerm);
  const ObjectiveContext ctx = s.Context(o);
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateObjective(ctx, s.theta).total);
  Counters(state, s);
}
BENCHMARK(BM_SimValue)->Unit(benchmark::kMicrosecond);

// One term switched on (the others are not evaluated), value and gradient.
void BM_TermValueAndGradient(benchmark::State& state) {
  const Scene& s = TheScene();
  const ObjectiveOptions o = OnlyTerm(static_cast<size_t>(state.range(0)));
  const ObjectiveContext ctx = s.Context(o);
  HandPose grad;
  for (auto _ : state) {
    benchmark::DoNotOptimize(EvaluateObjective(ctx, s.theta, &grad).total);
    benchmark::DoNotOptimize(grad.data());
  }
  state.SetLabel(std::string(kEnergyTerms[state.range(0)].key));
  Counters(state, s);
}
BENCHMARK(BM_TermValueAndGradient)
    ->DenseRange(0, kNumEnergyTerms - 1)
    ->Unit(benchmark::kMicrosecond);

void BM_ObjectiveValueAndGradient(benchmark::State& state) {
  const Scene& s = TheScene();
  const ObjectiveOptions o;
  const ObjectiveContext ctx = s.Context(o);
  HandPose grad;
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateObjective(ctx, s.theta, &grad).total);
  Counters(state, s);
}
BENCHMARK(BM_ObjectiveValueAndGradient)->Unit(benchmark::kMicrosecond);

// Value and gradient on coarser mixtures of the scene's frame (the quadtree's smallest
// leaf, pixels), as recovery's candidates see it.
void BM_ObjectiveCoarse(benchmark::State& state) {
  const Scene& s = TheScene();
  PreprocessOptions coarse = s.config.preprocess;
  coarse.min_leaf_px = static_cast<int>(state.range(0));
  const ImageMixture image =
      BuildImageMixture(FilterDepth(NoisyFrame(0, 1), coarse), s.camera, coarse);
  const ObjectiveOptions o;
  ObjectiveContext ctx = s.Context(o);
  ctx.image = &image;
  HandPose grad;
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateObjective(ctx, s.theta, &grad).total);
  state.counters["image_gaussians"] = static_cast<double>(image.gaussians.size());
}
BENCHMARK(BM_ObjectiveCoarse)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);

// The plain reference beside the fast objective (value only).
void BM_ObjectiveValueFast(benchmark::State& state) {
  const Scene& s = TheScene();
  const ObjectiveOptions o;
  const ObjectiveContext ctx = s.Context(o);
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateObjective(ctx, s.theta).total);
  Counters(state, s);
}
BENCHMARK(BM_ObjectiveValueFast)->Unit(benchmark::kMicrosecond);

void BM_ObjectiveValueReference(benchmark::State& state) {
  const Scene& s = TheScene();
  const ObjectiveOptions o;
  const ObjectiveContext ctx = s.Context(o);
  for (auto _ : state) benchmark::DoNotOptimize(EvaluateObjectiveReference(ctx, s.theta).total);
  Counters(state, s);
}
BENCHMARK(BM_ObjectiveValueReference)->Unit(benchmark::kMicrosecond);

// A whole tracked frame: preprocessing + the tracked frame's iterations (the first frame,
// with its initialisation and model fit, is done before timing starts). Arg: the tracked
// frame's rule, 1 = L-BFGS (the default, step.lbfgs_memory 6), 0 = per-parameter steps
// (step.lbfgs_memory 0), on the same frames in the same process.
void BM_WholeFrame(benchmark::State& state) {
  // A slow back-and-forth motion, so that the timing is of tracking, not of recovery.
  std::vector<DepthImage> frames;
  for (int i = 0; i < 16; ++i) frames.push_back(NoisyFrame(0.05 * (i < 8 ? i : 16 - i), 10 + i));
  TrackerConfig config;
  if (state.range(0) == 0) config.optimizer.lbfgs_memory = 0;
  Tracker tracker(Senz3dIntrinsics(), config);
  tracker.Step(frames[0]);
  size_t i = 0;
  double pre = 0, opt = 0, reinit = 0, iterations = 0;
  for (auto _ : state) {
    const FrameOutput out = tracker.Step(frames[i++ % frames.size()]);
    pre += out.diagnostics.preprocess_ms, opt += out.diagnostics.optimize_ms,
        reinit += out.diagnostics.reinitialised, iterations += out.diagnostics.iterations;
    benchmark::DoNotOptimize(out.theta.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["preprocess_ms"] = pre / n;
  state.counters["optimize_ms"] = opt / n;
  state.counters["iterations"] = iterations / n;
  state.counters["reinitialised"] = reinit;
}
BENCHMARK(BM_WholeFrame)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

// ---- Two hands (hands.count = 2) against one hand alone on the same frames: the
// benchmark subject's right hand on the image's left and its mirror image, a left hand,
// on the image's right, palms 150 mm apart at 330 mm; the same slow motion as
// BM_WholeFrame. The ratio of the two is what the two-hand target (<= 2.2x) is about.
DepthImage TwoHandFrame(double phase, uint64_t seed, bool with_left) {
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const datasets::SubjectHand subject = datasets::MakeSubject(datasets::SubjectMeasurementsOf(0));
  datasets::SubjectPose pose = BenchPose(phase);
  pose.wrist_in_camera_mm.x() -= 85;  // the right hand, on the image's left
  datasets::SurfaceScene scene = datasets::SubjectScene(
      subject, datasets::PoseSubjectHand(subject, pose), {0.08, -0.05, 1.0}, 850);
  if (with_left) {
    pose.wrist_in_camera_mm.x() += 20;  // its mirror image lands at +65 mm: not symmetric
    // Its capsules and boxes only: the wall is the right hand's scene's.
    const datasets::SurfaceScene left = datasets::MirrorX(datasets::SubjectScene(
        subject, datasets::PoseSubjectHand(subject, pose), {0.08, -0.05, 1.0}, 850));
    scene.capsules.insert(scene.capsules.end(), left.capsules.begin(), left.capsules.end());
    scene.boxes.insert(scene.boxes.end(), left.boxes.begin(), left.boxes.end());
  }
  return NoisyDepth(scene, camera, seed);
}

std::vector<DepthImage> TwoHandFrames(bool with_left) {
  std::vector<DepthImage> frames;
  for (int i = 0; i < 16; ++i)
    frames.push_back(TwoHandFrame(0.05 * (i < 8 ? i : 16 - i), 30 + i, with_left));
  return frames;
}

void BM_TwoHandFrame(benchmark::State& state) {
  const std::vector<DepthImage> frames = TwoHandFrames(true);
  TrackerConfig config;
  config.hands.count = 2;
  TwoHandTracker tracker(Senz3dIntrinsics(), config);
  tracker.Step(frames[0]);
  size_t i = 0;
  double pre = 0, opt = 0, tried = 0;
  for (auto _ : state) {
    const std::array<FrameOutput, 2> out = tracker.Step(frames[i++ % frames.size()]);
    for (const FrameOutput& hand : out) {
      pre += hand.diagnostics.preprocess_ms, opt += hand.diagnostics.optimize_ms;
      tried += hand.diagnostics.recovery_tried;
    }
    benchmark::DoNotOptimize(out[0].theta.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["preprocess_ms"] = pre / n, state.counters["optimize_ms"] = opt / n;
  state.counters["recovery_tried_per_hand"] = tried / (2 * n);
}
BENCHMARK(BM_TwoHandFrame)->Unit(benchmark::kMillisecond);

// Its baseline: the right hand alone, the left one not rendered.
void BM_OneHandOfTwoFrame(benchmark::State& state) {
  const std::vector<DepthImage> frames = TwoHandFrames(false);
  TrackerConfig config;
  config.hands.side = "right";
  Tracker tracker(Senz3dIntrinsics(), config);
  tracker.Step(frames[0]);
  size_t i = 0;
  double pre = 0, opt = 0, tried = 0;
  for (auto _ : state) {
    const FrameOutput out = tracker.Step(frames[i++ % frames.size()]);
    pre += out.diagnostics.preprocess_ms, opt += out.diagnostics.optimize_ms;
    tried += out.diagnostics.recovery_tried;
    benchmark::DoNotOptimize(out.theta.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["preprocess_ms"] = pre / n, state.counters["optimize_ms"] = opt / n;
  state.counters["recovery_tried_per_hand"] = tried / n;
}
BENCHMARK(BM_OneHandOfTwoFrame)->Unit(benchmark::kMillisecond);

// The stages of preprocessing, one by one, on the same frame as BM_Preprocess.
void BM_FilterDepth(benchmark::State& state) {
  const DepthImage depth = NoisyFrame(0, 1);
  const PreprocessOptions options;
  DepthImage filtered;
  for (auto _ : state) {
    FilterDepth(depth, options, filtered);
    benchmark::DoNotOptimize(filtered.depth_mm.data());
  }
}
BENCHMARK(BM_FilterDepth)->Unit(benchmark::kMicrosecond);

void BM_QuadtreeAndMixture(benchmark::State& state) {
  const PreprocessOptions options;
  const DepthImage filtered = FilterDepth(NoisyFrame(0, 1), options);
  for (auto _ : state)
    benchmark::DoNotOptimize(BuildImageMixture(filtered, Senz3dIntrinsics(), options).self_overlap);
}
BENCHMARK(BM_QuadtreeAndMixture)->Unit(benchmark::kMicrosecond);

// The hand blob (centroid, axes, ends) that places the rest-pose hypotheses of the first
// frame and of each recovery.
void BM_FindHandBlob(benchmark::State& state) {
  const PreprocessOptions options;
  const DepthImage filtered = FilterDepth(NoisyFrame(0, 1), options);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        FindHandBlob(filtered, Senz3dIntrinsics(), options.near_mm, options.far_mm).pixels);
  }
}
BENCHMARK(BM_FindHandBlob)->Unit(benchmark::kMicrosecond);

// The silhouette IoU of a pose against the data, as the tracker's recovery test takes it
// (the data's mask once per frame, the model's for each pose tested).
void BM_SilhouetteIoU(benchmark::State& state) {
  const Scene& s = TheScene();
  const std::vector<uint8_t> data =
      DataSilhouette(FilterDepth(NoisyFrame(0, 1), s.config.preprocess));
  for (auto _ : state)
    benchmark::DoNotOptimize(SilhouetteIoU(ModelSilhouette(s.model, s.theta, s.camera), data));
}
BENCHMARK(BM_SilhouetteIoU)->Unit(benchmark::kMicrosecond);

void BM_DataSilhouette(benchmark::State& state) {
  const DepthImage filtered = FilterDepth(NoisyFrame(0, 1), PreprocessOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(DataSilhouette(filtered).data());
}
BENCHMARK(BM_DataSilhouette)->Unit(benchmark::kMicrosecond);

// ---- How cost grows. A tracked frame (preprocessing + 10 iterations) with recovery off,
// so that every frame does the same work; frames alternate between two nearby poses.
void TrackedFrames(benchmark::State& state, const CameraIntrinsics& camera, TrackerConfig config) {
  config.recovery.enabled = false;
  const std::vector<DepthImage> frames = {NoisyFrame(0, 21, camera), NoisyFrame(0.05, 22, camera)};
  Tracker tracker(camera, config);
  tracker.Step(frames[0]);
  size_t i = 0;
  double gaussians = 0;
  for (auto _ : state) {
    const FrameOutput out = tracker.Step(frames[++i % 2]);
    gaussians += out.diagnostics.image_gaussians;
    benchmark::DoNotOptimize(out.theta.data());
  }
  state.counters["image_gaussians"] = gaussians / static_cast<double>(state.iterations());
}

// Image Gaussians via the quadtree threshold c (mm).
void BM_ScaleQuadtreeC(benchmark::State& state) {
  TrackerConfig config;
  config.preprocess.quadtree_c_mm = static_cast<double>(state.range(0));
  TrackedFrames(state, Senz3dIntrinsics(), config);
  state.counters["c_mm"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_ScaleQuadtreeC)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(40)
    ->Arg(80)
    ->Unit(benchmark::kMicrosecond);

// Image Gaussians via the resolution: 320x240 and 640x480 (the same scene).
void BM_ScaleResolution(benchmark::State& state) {
  TrackedFrames(state, ScaledCamera(static_cast<int>(state.range(0))), TrackerConfig{});
  state.counters["width_px"] = 320.0 * static_cast<double>(state.range(0));
}
BENCHMARK(BM_ScaleResolution)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_ScaleIterations(benchmark::State& state) {
  TrackerConfig config;
  config.optimizer.iterations = static_cast<int>(state.range(0));
  TrackedFrames(state, Senz3dIntrinsics(), config);
  state.counters["iterations"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_ScaleIterations)
    ->Arg(1)
    ->Arg(2)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(40)
    ->Unit(benchmark::kMicrosecond);

// Model Gaussians: the default model's 46, every other one (23), or each repeated k times
// with its copies spread along the bone's x axis; 10 iterations on the scene's image.
HandModel ModelWithGaussians(int per_gaussian_times_2) {
  const HandModel base = MakeHandModel();
  HandModel m = base;
  m.gaussians.clear();
  for (size_t j = 0; j < base.gaussians.size(); ++j) {
    if (per_gaussian_times_2 == 1) {
      if (j % 2 == 0) m.gaussians.push_back(base.gaussians[j]);
      continue;
    }
    const int k = per_gaussian_times_2 / 2;
    for (int c = 0; c < k; ++c) {
      ModelGaussian g = base.gaussians[j];
      g.offset_in_bone.x() += g.sigma_mm * (c - 0.5 * (k - 1)) * 0.5;
      m.gaussians.push_back(g);
    }
  }
  return m;
}

void BM_ScaleModelGaussians(benchmark::State& state) {
  const Scene& s = TheScene();
  const HandModel model = ModelWithGaussians(static_cast<int>(state.range(0)));
  const ObjectiveOptions o;
  const ObjectiveContext ctx{
      &s.image, &s.camera, &model, &o, ModelSelfOverlap(model, o.collision_sigma_scale),
      s.theta,  s.theta};
  const OptimizerOptions optimizer;
  for (auto _ : state)
    benchmark::DoNotOptimize(MaximiseObjective(ctx, s.theta, optimizer, 10).terms.total);
  state.counters["model_gaussians"] = static_cast<double>(model.gaussians.size());
  state.counters["image_gaussians"] = static_cast<double>(s.image.gaussians.size());
}
BENCHMARK(BM_ScaleModelGaussians)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(6)
    ->Arg(8)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace handtrack

BENCHMARK_MAIN();
