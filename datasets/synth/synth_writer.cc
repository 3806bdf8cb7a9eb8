#include "datasets/synth/synth_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "datasets/depth_png.h"
#include "datasets/hands_overlap_text.h"
#include "datasets/label_text.h"
#include "datasets/synth/ground_truth_points.h"
#include "datasets/synth/hands_overlap.h"
#include "datasets/synth/scene_mirror.h"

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

void Append(const SurfaceScene& part, SurfaceScene& scene) {
  scene.capsules.insert(scene.capsules.end(), part.capsules.begin(), part.capsules.end());
  scene.boxes.insert(scene.boxes.end(), part.boxes.begin(), part.boxes.end());
}

void CheckSequence(const SyntheticSequence& s) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(fmt::format("synthetic sequence {}: {}", s.name, what));
  };
  if (s.hands.empty() || s.hands.size() > 2)
    fail(fmt::format("{} hands (one or two)", s.hands.size()));
  if (s.hands.size() == 2 && s.hands[0].side == s.hands[1].side)
    fail(fmt::format("two {} hands", HandSideName(s.hands[0].side)));
  for (const SyntheticHand& hand : s.hands) {
    if (hand.poses.size() != s.hands[0].poses.size())
      fail(fmt::format("{} and {} poses", s.hands[0].poses.size(), hand.poses.size()));
  }
  if (!s.objects.empty() && s.objects.size() != s.hands[0].poses.size())
    fail(fmt::format("{} frames of objects for {} poses", s.objects.size(),
                     s.hands[0].poses.size()));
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

nlohmann::json FingertipSpeed(const std::vector<LandmarkPoints>& truth) {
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
  CheckSequence(sequence);
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const std::vector<SyntheticHand>& hands = sequence.hands;
  const bool two_hands = hands.size() == 2;
  const size_t n = hands[0].poses.size();
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::filesystem::path seq_dir = out_dir / sequence.name;
  const std::filesystem::path depth_dir = seq_dir / "tof" / "depth";
  std::filesystem::create_directories(depth_dir);
  std::filesystem::create_directories(seq_dir / "annotations");

  WrittenSequence out;
  out.truth.assign(hands.size(), std::vector<LandmarkPoints>(n));
  if (two_hands) out.hands_overlap_px.resize(n);
  std::vector<std::vector<uint16_t>> raw(n);
  // Frames are independent: each worker renders every threads-th one.
  auto render = [&](int worker) {
    for (size_t f = worker; f < n; f += threads) {
      SurfaceScene scene;
      scene.wall_normal = sequence.wall_normal.normalized();
      scene.wall_offset_mm = sequence.wall_offset_mm;
      std::vector<DepthImage> alone;  // two hands: each hand's own silhouette
      for (size_t h = 0; h < hands.size(); ++h) {
        const SyntheticHand& hand = hands[h];
        const bool mirror = hand.side == HandSide::kLeft;
        const PosedSubject posed = PoseSubjectHand(hand.subject, hand.poses[f]);
        out.truth[h][f] = GroundTruthPoints(hand.subject, posed);
        SurfaceScene part = SubjectScene(hand.subject, posed, scene.wall_normal, 0);
        if (mirror) {
          part = MirrorX(part);
          for (Eigen::Vector3d& p : out.truth[h][f]) p = MirrorX(p);
        }
        Append(part, scene);
        if (two_hands) {
          SurfaceScene silhouette = SubjectScene(hand.subject, posed, scene.wall_normal, 0,
                                                 /*with_forearm=*/false);
          if (mirror) silhouette = MirrorX(silhouette);
          alone.push_back(RenderPrimitives(silhouette, camera));
        }
      }
      if (!sequence.objects.empty()) {
        for (const TaperedCapsule& c : sequence.objects[f]) scene.capsules.push_back(c);
      }
      raw[f] = ApplyTofNoise(RenderDepth(scene, camera), noise,
                             FrameSeed(seed, sequence_index, static_cast<int>(f)));
      if (two_hands) out.hands_overlap_px[f] = HandsOverlapPx(alone[0], alone[1]);
      WriteDepthPng(depth_dir / fmt::format("depth_{:05d}.png", f), camera.width, camera.height,
                    raw[f]);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(render, t);
  for (std::thread& t : pool) t.join();

  std::vector<std::vector<Label2dFrame>> truth_2d(hands.size());
  for (size_t h = 0; h < hands.size(); ++h) {
    std::vector<LabelFrame> truth(n);
    truth_2d[h].resize(n);
    for (size_t f = 0; f < n; ++f) {
      for (int i = 0; i < kNumLabelPoints; ++i) {
        const Eigen::Vector3d& p = out.truth[h][f][i];
        truth[f].point_mm[i] = p;
        truth[f].valid[i] = true;
        truth_2d[h][f].uv[i] = camera.Project(p).value_or(Eigen::Vector2d(-1, -1));
        truth_2d[h][f].valid[i] = p.z() > 0;
      }
    }
    // One right hand: Dexter 1's own layout; otherwise a folder per side.
    const std::filesystem::path label_dir =
        hands.size() == 1 && hands[h].side == HandSide::kRight
            ? seq_dir / "annotations"
            : seq_dir / "annotations" / std::string(HandSideName(hands[h].side));
    std::filesystem::create_directories(label_dir);
    WritePos3D(label_dir / "Pos3D.txt", truth);
    WritePos2D(label_dir / "Pos2D.txt", truth_2d[h]);
  }
  if (two_hands)
    WriteHandsOverlap(seq_dir / "annotations" / "hands_overlap.txt", out.hands_overlap_px);

  for (size_t f : {n / 5, (3 * n) / 5}) {
    if (f >= n) continue;
    ContactTile tile{RawToDepth(raw[f], camera.width, camera.height),
                     {},
                     fmt::format("{} #{}", sequence.name, f)};
    for (size_t h = 0; h < hands.size(); ++h) {
      for (int i = 0; i < kNumLabelPoints; ++i) tile.points.push_back(truth_2d[h][f].uv[i]);
    }
    out.tiles.push_back(std::move(tile));
  }
  return out;
}

}  // namespace handtrack::datasets
