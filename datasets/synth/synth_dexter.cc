#include "datasets/synth/synth_dexter.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "datasets/camera_file.h"
#include "datasets/contact_sheet.h"
#include "datasets/depth_png.h"
#include "datasets/label_axes.h"
#include "datasets/label_text.h"
#include "datasets/synth/surface_renderer.h"

namespace handtrack::datasets {
namespace {

// Dexter 1's labels, read as (x, y, z), are a right hand with the palm towards the camera
// in a frame with x left and y up; negating x and y gives the canonical OpenCV axes and
// keeps it a right hand (see datasets/dexter1_annotations/PROVENANCE.md for the check).
constexpr LabelAxes kDexterLabelAxes = LabelAxes::kNegateXY;

uint64_t FrameSeed(uint64_t seed, int sequence_index, int frame) {
  NoiseRng mix(seed * 0x100000001B3ull + static_cast<uint64_t>(sequence_index) * 1000003ull +
               static_cast<uint64_t>(frame));
  return mix.Next();
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

// Markers that were not annotated, filled in by linear interpolation between the nearest
// annotated frames before and after (held at the ends), so that the subject moves through
// such gaps smoothly instead of being fitted to the few points left.
std::vector<LabelFrame> FillMissingMarkers(const std::vector<LabelFrame>& labels) {
  std::vector<LabelFrame> out = labels;
  const int n = static_cast<int>(labels.size());
  for (int i = 0; i < kNumLabelPoints; ++i) {
    int before = -1;
    for (int f = 0; f < n; ++f) {
      if (labels[f].valid[i]) {
        before = f;
        continue;
      }
      int after = f + 1;
      while (after < n && !labels[after].valid[i]) ++after;
      if (before < 0 && after >= n) continue;  // never annotated: stays missing
      const Eigen::Vector3d& a = labels[before >= 0 ? before : after].point_mm[i];
      const Eigen::Vector3d& b = labels[after < n ? after : before].point_mm[i];
      const double t = (before >= 0 && after < n) ? double(f - before) / (after - before) : 0.0;
      out[f].point_mm[i] = a + t * (b - a);
      out[f].valid[i] = true;
    }
  }
  return out;
}

double MeanResidual(const std::array<Eigen::Vector3d, 6>& fitted, const LabelFrame& labels) {
  double sum = 0;
  int n = 0;
  for (int i = 0; i < kNumLabelPoints; ++i) {
    if (labels.valid[i]) sum += (fitted[i] - labels.point_mm[i]).norm(), ++n;
  }
  return n > 0 ? sum / n : 0;
}

DepthImage RawToDepth(const std::vector<uint16_t>& raw, int w, int h) {
  DepthImage d(w, h);
  for (size_t i = 0; i < raw.size(); ++i) d.depth_mm[i] = raw[i] < kNoDepth ? raw[i] : 0.f;
  return d;
}

}  // namespace

const std::vector<std::string>& Dexter1SequenceNames() {
  static const std::vector<std::string> kNames = {"adbadd", "fingercount", "fingerwave", "flexex1",
                                                  "pinch",  "random",      "tigergrasp"};
  return kNames;
}

SynthReport GenerateSynthDexter(const SynthOptions& options,
                                const std::function<void(const std::string&)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string>& names =
      options.sequences.empty() ? Dexter1SequenceNames() : options.sequences;
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const SubjectHand subject = BenchmarkSubject();
  const int threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  std::filesystem::create_directories(options.out_dir);
  WriteCameraJson(options.out_dir / "camera.json", camera);

  SynthReport report;
  std::vector<ContactTile> tiles;
  nlohmann::json info_sequences = nlohmann::json::object();
  for (size_t s = 0; s < names.size(); ++s) {
    const std::string& name = names[s];
    const auto all_labels = ReadPos3D(options.annotations_dir / (name + ".txt"));
    const size_t n = options.max_frames >= 0
                         ? std::min(all_labels.size(), static_cast<size_t>(options.max_frames))
                         : all_labels.size();

    // Fit the subject to the (gap-filled) labels frame by frame, each from the last.
    std::vector<LabelFrame> labels(n);
    for (size_t f = 0; f < n; ++f) labels[f] = ApplyLabelAxes(kDexterLabelAxes, all_labels[f]);
    const std::vector<LabelFrame> targets = FillMissingMarkers(labels);
    std::vector<LabelIkResult> fits(n);
    std::optional<HandPose> previous;
    for (size_t f = 0; f < n; ++f) {
      fits[f] = FitLabels(subject, targets[f], previous, options.ik);
      previous = fits[f].theta;
      fits[f].mean_residual_mm = MeanResidual(fits[f].surface_points, labels[f]);
    }
    std::vector<double> residuals;  // against the labels that were really annotated
    for (size_t f = 0; f < n; ++f) {
      if (std::count(labels[f].valid.begin(), labels[f].valid.end(), true) > 0)
        residuals.push_back(fits[f].mean_residual_mm);
    }

    // Render, add noise and write every frame; frames are independent.
    const std::filesystem::path seq_dir = options.out_dir / name;
    const std::filesystem::path depth_dir = seq_dir / "tof" / "depth";
    std::filesystem::create_directories(depth_dir);
    std::filesystem::create_directories(seq_dir / "annotations");
    std::vector<std::vector<uint16_t>> raw(n);
    auto render = [&](int worker) {
      for (size_t f = worker; f < n; f += threads) {
        const SurfaceScene scene =
            PoseSubject(subject, fits[f].theta, options.wall_normal, options.wall_offset_mm);
        raw[f] = ApplyTofNoise(RenderDepth(scene, camera), options.noise,
                               FrameSeed(options.seed, static_cast<int>(s), static_cast<int>(f)));
        WriteDepthPng(depth_dir / fmt::format("depth_{:05d}.png", f), camera.width, camera.height,
                      raw[f]);
      }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(render, t);
    for (std::thread& t : pool) t.join();

    std::vector<LabelFrame> truth(n);
    std::vector<Label2dFrame> truth_2d(n);
    for (size_t f = 0; f < n; ++f) {
      for (int i = 0; i < kNumLabelPoints; ++i) {
        truth[f].point_mm[i] = fits[f].surface_points[i];
        truth[f].valid[i] = true;
        truth_2d[f].uv[i] =
            camera.Project(fits[f].surface_points[i]).value_or(Eigen::Vector2d(-1, -1));
        truth_2d[f].valid[i] = fits[f].surface_points[i].z() > 0;
      }
    }
    WritePos3D(seq_dir / "annotations" / "Pos3D.txt", truth);
    WritePos2D(seq_dir / "annotations" / "Pos2D.txt", truth_2d);

    for (size_t f : {n / 5, (3 * n) / 5}) {
      if (f >= n || tiles.size() >= 8) continue;
      ContactTile tile{
          RawToDepth(raw[f], camera.width, camera.height), {}, fmt::format("{} #{}", name, f)};
      for (int i = 0; i < kNumLabelPoints; ++i) tile.points.push_back(truth_2d[f].uv[i]);
      tiles.push_back(std::move(tile));
    }

    SynthSequenceReport seq{name, static_cast<int>(n), Percentile(residuals, 0.5),
                            Percentile(residuals, 0.95)};
    report.sequences.push_back(seq);
    info_sequences[name] = {{"frames", seq.frames},
                            {"ik_residual_median_mm", seq.ik_residual_median_mm},
                            {"ik_residual_p95_mm", seq.ik_residual_p95_mm}};
    if (progress) {
      progress(
          fmt::format("synth: {:<12} {:4d} frames, IK residual median {:.2f} mm, p95 {:.2f} mm",
                      name, seq.frames, seq.ik_residual_median_mm, seq.ik_residual_p95_mm));
    }
  }
  WriteContactSheet(options.out_dir / "contact_sheet.png", tiles);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const nlohmann::json info = {{"dataset", "synthdexter"},
                               {"seed", options.seed},
                               {"label_axes_of_source", LabelAxesName(kDexterLabelAxes)},
                               {"noise",
                                {{"sigma_at_300mm", options.noise.sigma_at_300mm},
                                 {"flying_jump_mm", options.noise.flying_jump_mm},
                                 {"flying_probability", options.noise.flying_probability},
                                 {"dropout_probability", options.noise.dropout_probability}}},
                               {"sequences", info_sequences}};
  std::ofstream(options.out_dir / "synth_info.json") << info.dump(2) << "\n";
  return report;
}

}  // namespace handtrack::datasets
