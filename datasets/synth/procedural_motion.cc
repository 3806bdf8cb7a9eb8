#include "datasets/synth/procedural_motion.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "datasets/synth/tof_noise.h"

namespace handtrack::datasets {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
using Joints = Eigen::Matrix<double, kNumSubjectDofs, 1>;  // SubjectDofs() order

// Index into Joints of a digit's joint component (SubjectDofs order: thumb's 5 first, then
// 4 per finger: MCP flexion, MCP abduction, PIP, DIP).
int Dof(int digit, int segment, JointAxis axis) {
  const auto& dofs = SubjectDofs();
  for (int i = 0; i < kNumSubjectDofs; ++i) {
    if (dofs[i].digit == digit && dofs[i].segment == segment && dofs[i].axis == axis) return i;
  }
  throw std::logic_error("no such joint component");
}

double MinimumJerk(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * t * (10 - 15 * t + 6 * t * t);
}

class Draw {
 public:
  explicit Draw(uint64_t seed) : rng_(seed) {}
  double Uniform(double lo, double hi) { return lo + (hi - lo) * rng_.Uniform(); }
  int Index(int n) { return std::min(n - 1, static_cast<int>(rng_.Uniform() * n)); }

 private:
  NoiseRng rng_;
};

// Finger d (1..4) at MCP / PIP flexion in rad, DIP following PIP.
void Flex(Joints& q, int d, double mcp, double pip) {
  q[Dof(d, 0, kFlexion)] = mcp;
  q[Dof(d, 1, kFlexion)] = pip;
  q[Dof(d, 2, kFlexion)] = 0.65 * pip;
}

Joints Open(Draw& draw) {
  Joints q = Joints::Zero();
  for (int d = 1; d < kDigits; ++d)
    Flex(q, d, draw.Uniform(0, 15) * kDeg, draw.Uniform(0, 15) * kDeg);
  q[Dof(0, 0, kAbduction)] = draw.Uniform(0, 20) * kDeg;
  return q;
}

void FingerCurled(Joints& q, int d, Draw& draw) {
  Flex(q, d, draw.Uniform(70, 88) * kDeg, draw.Uniform(85, 100) * kDeg);
}

void ThumbTucked(Joints& q, Draw& draw) {
  q[Dof(0, 0, kAbduction)] = draw.Uniform(-10, 5) * kDeg;
  q[Dof(0, 0, kFlexion)] = draw.Uniform(0, 15) * kDeg;
  q[Dof(0, 0, kTwist)] = draw.Uniform(20, 40) * kDeg;
  q[Dof(0, 1, kFlexion)] = draw.Uniform(30, 50) * kDeg;
  q[Dof(0, 2, kFlexion)] = draw.Uniform(30, 60) * kDeg;
}

Joints Fist(Draw& draw) {
  Joints q = Joints::Zero();
  for (int d = 1; d < kDigits; ++d) FingerCurled(q, d, draw);
  ThumbTucked(q, draw);
  return q;
}

Joints Spread(Draw& draw) {
  Joints q = Open(draw);
  const double a = draw.Uniform(0.6, 1.0);
  q[Dof(1, 0, kAbduction)] = a * 22 * kDeg;
  q[Dof(2, 0, kAbduction)] = a * 4 * kDeg;
  q[Dof(3, 0, kAbduction)] = -a * 14 * kDeg;
  q[Dof(4, 0, kAbduction)] = -a * 26 * kDeg;
  q[Dof(0, 0, kAbduction)] = a * 55 * kDeg;
  return q;
}

// The thumb's tip brought towards finger d's.
Joints Pinch(int d, Draw& draw) {
  Joints q = Open(draw);
  q[Dof(0, 0, kAbduction)] = draw.Uniform(25, 40) * kDeg;
  q[Dof(0, 0, kFlexion)] = draw.Uniform(5, 15) * kDeg;
  q[Dof(0, 0, kTwist)] = (30 + 3 * d) * kDeg;
  q[Dof(0, 1, kFlexion)] = (15 + 6 * d) * kDeg;
  q[Dof(0, 2, kFlexion)] = draw.Uniform(15, 35) * kDeg;
  Flex(q, d, (35 + 8 * d) * kDeg, draw.Uniform(45, 65) * kDeg);
  return q;
}

// n fingers extended in the counting order index, middle, ring, little, thumb.
Joints Count(int n, Draw& draw) {
  Joints q = Fist(draw);
  for (int k = 0; k < std::min(n, 4); ++k)
    Flex(q, 1 + k, draw.Uniform(0, 10) * kDeg, draw.Uniform(0, 10) * kDeg);
  if (n >= 5) {
    q[Dof(0, 0, kAbduction)] = draw.Uniform(35, 55) * kDeg;
    q[Dof(0, 0, kTwist)] = 0;
    q[Dof(0, 1, kFlexion)] = draw.Uniform(0, 10) * kDeg;
    q[Dof(0, 2, kFlexion)] = draw.Uniform(0, 10) * kDeg;
  }
  return q;
}

// A flexion wave: each finger in turn curls while its neighbours half follow.
std::vector<Joints> Wave(Draw& draw) {
  std::vector<Joints> keys;
  const bool forward = draw.Uniform(0, 1) < 0.5;
  for (int step = 0; step < 5; ++step) {
    Joints q = Open(draw);
    const int lead = forward ? 1 + step : 4 - step + 1;
    for (int d = 1; d < kDigits; ++d) {
      const double w = std::max(0.0, 1.0 - 0.5 * std::abs(d - lead));
      Flex(q, d, w * 80 * kDeg, w * 90 * kDeg);
    }
    keys.push_back(q);
  }
  return keys;
}

std::vector<Joints> Primitive(const std::string& kind, Draw& draw) {
  if (kind == "waves") return Wave(draw);
  if (kind == "spreads") return {Spread(draw), Open(draw), Spread(draw)};
  if (kind == "fists") return {Fist(draw), Open(draw), Fist(draw)};
  if (kind == "pinches") {
    const int d = 1 + draw.Index(4);
    return {Pinch(d, draw), Open(draw), Pinch(1 + draw.Index(4), draw)};
  }
  std::vector<Joints> keys;  // counting, up or down
  const bool up = draw.Uniform(0, 1) < 0.5;
  for (int n = 0; n <= 5; ++n) keys.push_back(Count(up ? n : 5 - n, draw));
  return keys;
}

// A rotation of the hand from its rest orientation (palm towards the camera, fingers up):
// camera-frame rotation vector, rad.
Eigen::Vector3d RandomTurn(Draw& draw, bool fast) {
  Eigen::Vector3d turn(draw.Uniform(-35, 35), draw.Uniform(-50, 50), draw.Uniform(-40, 40));
  if (fast) turn.y() = (draw.Uniform(0, 1) < 0.5 ? -1 : 1) * draw.Uniform(60, 100);
  return turn * kDeg;
}

}  // namespace

const std::vector<std::string>& MotionThemes() {
  static const std::vector<std::string> kThemes = {"waves",    "spreads", "pinches",
                                                   "counting", "fists",   "mixed"};
  return kThemes;
}

std::vector<SubjectPose> ProceduralMotion(const SubjectHand& subject, const MotionOptions& options,
                                          uint64_t seed) {
  const auto& themes = MotionThemes();
  if (std::find(themes.begin(), themes.end(), options.theme) == themes.end())
    throw std::invalid_argument(fmt::format("unknown motion theme '{}'", options.theme));
  if (!(options.global_pace > 0) || !std::isfinite(options.global_pace))
    throw std::invalid_argument(
        fmt::format("motion global_pace must be finite and > 0, not {}", options.global_pace));
  Draw draw(seed);
  const int n = options.frames;
  auto speed = [&](int f) { return f < options.slow_frames ? 0.6 : 1.0; };

  // Articulation: keyframes of primitives, each reached with a minimum-jerk move and held.
  std::vector<Joints> joints(n, Joints::Zero());
  Joints current = Open(draw);
  for (int f = 0; f < n;) {
    const std::string kind = options.theme != "mixed" && draw.Uniform(0, 1) < 0.6
                                 ? options.theme
                                 : themes[draw.Index(static_cast<int>(themes.size()) - 1)];
    for (const Joints& target : Primitive(kind, draw)) {
      const int move =
          std::max(2, static_cast<int>(draw.Uniform(0.2, 0.5) * options.fps / speed(f)));
      const int hold = static_cast<int>(draw.Uniform(0.0, 0.4) * options.fps / speed(f));
      const Joints from = current;
      for (int k = 0; k < move + hold && f < n; ++k, ++f)
        joints[f] = from + MinimumJerk(double(k + 1) / move) * (target - from);
      current = target;
      if (f >= n) break;
    }
  }

  // Global motion: waypoints of the palm landmark's position and of the hand's turn, passed
  // through by a Catmull-Rom spline (the hand does not stop at each one).
  const Eigen::Matrix3d rest = PalmTowardsCamera();
  const Eigen::Vector3d centre(40, 10, 340);
  std::vector<Eigen::Vector3d> palm_keys = {centre}, turn_keys = {Eigen::Vector3d::Zero()};
  std::vector<int> key_frame = {0};
  while (key_frame.back() < n) {
    const bool fast = draw.Uniform(0, 1) < 0.2;
    palm_keys.push_back(centre + Eigen::Vector3d(draw.Uniform(-80, 80), draw.Uniform(-45, 45),
                                                 draw.Uniform(-55, 60)));
    turn_keys.push_back(RandomTurn(draw, fast));
    const double seconds =
        (fast ? draw.Uniform(0.15, 0.35) : draw.Uniform(0.25, 0.75)) / options.global_pace;
    key_frame.push_back(key_frame.back() + std::max(2, static_cast<int>(seconds * options.fps /
                                                                        speed(key_frame.back()))));
  }
  auto spline = [&](const std::vector<Eigen::Vector3d>& keys, size_t i, double u) {
    const Eigen::Vector3d& p0 = keys[i > 0 ? i - 1 : 0];
    const Eigen::Vector3d& p1 = keys[i];
    const Eigen::Vector3d& p2 = keys[i + 1];
    const Eigen::Vector3d& p3 = keys[std::min(i + 2, keys.size() - 1)];
    return 0.5 * (2 * p1 + (p2 - p0) * u + (2 * p0 - 5 * p1 + 4 * p2 - p3) * u * u +
                  (3 * p1 - p0 - 3 * p2 + p3) * u * u * u);
  };
  std::vector<Eigen::Vector3d> palm(n), turn(n);
  for (size_t i = 0; i + 1 < key_frame.size(); ++i) {
    for (int f = key_frame[i]; f < std::min(key_frame[i + 1], n); ++f) {
      const double u = double(f - key_frame[i]) / (key_frame[i + 1] - key_frame[i]);
      palm[f] = spline(palm_keys, i, u);
      turn[f] = spline(turn_keys, i, u);
    }
  }

  std::vector<SubjectPose> poses(n);
  const auto& dofs = SubjectDofs();
  for (int f = 0; f < n; ++f) {
    SubjectPose& pose = poses[f];
    const Eigen::Matrix3d rotation = RotationFromVector(turn[f]) * rest;
    pose.camera_from_wrist = Eigen::Quaterniond(rotation);
    pose.wrist_in_camera_mm = palm[f] - rotation * subject.palm_landmark_in_wrist_mm;
    for (int i = 0; i < kNumSubjectDofs; ++i) DofValue(pose, dofs[i]) = joints[f][i];
    pose = ClampToSubjectLimits(pose);
  }
  return poses;
}

}  // namespace handtrack::datasets
