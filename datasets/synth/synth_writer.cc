#include "datasets/synth/synth_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "datasets/depth_png.h"
#include "datasets/label_text.h"
#include "datasets/synth/ground_truth_points.h"
#include "datasets/synth/surface_renderer.h"

namespace handtrack::datasets {
namespace {

uint64_t FrameSeed(uint64_t seed, int sequence_index, int frame) {
  NoiseRng mix(seed * 0x100000001B3ull + static_cast<uint64_t>(sequence_index) * 1000003ull +
               static_cast<uint64_t>(frame));
  return mix.Next();
}

DepthImage RawToDepth(const std::vector<uint16_t>& raw, int w, int h) {
  DepthImage d(w, h);
  for (size_t i = 0; i < raw.size(); ++i) d.depth_mm[i] = raw[i] < kNoDepth ? raw[i] : 0.f;
  return d;
}

}  // namespace

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

nlohmann::json NoiseJson(const TofNoiseOptions& noise) {
  return {{"sigma_at_300mm", noise.sigma_at_300mm},
          {"flying_jump_mm", noise.flying_jump_mm},
          {"flying_probability", noise.flying_probability},
          {"dropout_probability", noise.dropout_probability}};
}

nlohmann::json FingertipSpeed(const std::vector<std::array<Eigen::Vector3d, kDigits + 1>>& truth) {
  std::vector<double> speed;
  for (size_t f = 1; f < truth.size(); ++f) {
    double sum = 0;
    for (int d = 0; d < kDigits; ++d) sum += (truth[f][d] - truth[f - 1][d]).norm();
    speed.push_back(sum / kDigits);
  }
  return {
      {"median_mm_per_frame", Percentile(speed, 0.5)},
      {"p95_mm_per_frame", Percentile(speed, 0.95)},
      {"max_mm_per_frame", speed.empty() ? 0.0 : *std::max_element(speed.begin(), speed.end())}};
}

WrittenSequence WriteSyntheticSequence(const std::filesystem::path& out_dir,
                                       const SyntheticSequence& sequence,
                                       const TofNoiseOptions& noise, uint64_t seed,
                                       int sequence_index, int threads) {
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const size_t n = sequence.poses.size();
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::filesystem::path seq_dir = out_dir / sequence.name;
  const std::filesystem::path depth_dir = seq_dir / "tof" / "depth";
  std::filesystem::create_directories(depth_dir);
  std::filesystem::create_directories(seq_dir / "annotations");

  WrittenSequence out;
  out.truth.resize(n);
  std::vector<std::vector<uint16_t>> raw(n);
  // Frames are independent: each worker renders every threads-th one.
  auto render = [&](int worker) {
    for (size_t f = worker; f < n; f += threads) {
      const PosedSubject posed = PoseSubjectHand(sequence.subject, sequence.poses[f]);
      out.truth[f] = GroundTruthPoints(sequence.subject, posed);
      const SurfaceScene scene =
          SubjectScene(sequence.subject, posed, sequence.wall_normal, sequence.wall_offset_mm);
      raw[f] = ApplyTofNoise(RenderDepth(scene, camera), noise,
                             FrameSeed(seed, sequence_index, static_cast<int>(f)));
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
      truth[f].point_mm[i] = out.truth[f][i];
      truth[f].valid[i] = true;
      truth_2d[f].uv[i] = camera.Project(out.truth[f][i]).value_or(Eigen::Vector2d(-1, -1));
      truth_2d[f].valid[i] = out.truth[f][i].z() > 0;
    }
  }
  WritePos3D(seq_dir / "annotations" / "Pos3D.txt", truth);
  WritePos2D(seq_dir / "annotations" / "Pos2D.txt", truth_2d);

  for (size_t f : {n / 5, (3 * n) / 5}) {
    if (f >= n) continue;
    ContactTile tile{RawToDepth(raw[f], camera.width, camera.height),
                     {},
                     fmt::format("{} #{}", sequence.name, f)};
    for (int i = 0; i < kNumLabelPoints; ++i) tile.points.push_back(truth_2d[f].uv[i]);
    out.tiles.push_back(std::move(tile));
  }
  return out;
}

}  // namespace handtrack::datasets
