#include "eval/failure_kinds.h"

#include <algorithm>
#include <array>
#include <limits>
#include <numeric>

#include "eval/metrics.h"

namespace handtrack::eval {
namespace {

constexpr std::array<std::string_view, kNumFailureKinds> kNames = {"none", "mirrored", "misnamed",
                                                                   "displaced", "other"};

// Mean distance of estimate tip i to truth tip order[i].
double RenamedError(const Fingertips& estimate, const datasets::LabelFrame& truth,
                    const std::array<int, 5>& order) {
  double sum = 0;
  for (int i = 0; i < 5; ++i) sum += (estimate[i] - truth.point_mm[order[i]]).norm();
  return sum / 5;
}

}  // namespace

std::string_view FailureKindName(FailureKind kind) { return kNames[static_cast<int>(kind)]; }

std::optional<FailureKind> FailureKindOf(std::string_view name) {
  for (int k = 0; k < kNumFailureKinds; ++k)
    if (kNames[k] == name) return static_cast<FailureKind>(k);
  return std::nullopt;
}

FailureKind ClassifyFailure(const Fingertips& estimate, const datasets::LabelFrame& truth) {
  const std::optional<double> error = FrameFingertipError(estimate, truth);
  if (!error || *error <= kFailureMm) return FailureKind::kNone;
  if (!std::all_of(truth.valid.begin(), truth.valid.begin() + 5, [](bool v) { return v; }))
    return FailureKind::kOther;
  // The best renaming of the tips other than the identity (all 119 of them).
  constexpr std::array<int, 5> kMirror = {4, 3, 2, 1, 0};
  std::array<int, 5> order;
  std::iota(order.begin(), order.end(), 0);
  double renamed = std::numeric_limits<double>::infinity(),
         mirrored = RenamedError(estimate, truth, kMirror);
  while (std::next_permutation(order.begin(), order.end()))
    renamed = std::min(renamed, RenamedError(estimate, truth, order));
  // The tips all moved by their mean offset from the labels.
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  for (int i = 0; i < 5; ++i) offset += truth.point_mm[i] - estimate[i];
  offset /= 5;
  double displaced = 0;
  for (int i = 0; i < 5; ++i) displaced += (estimate[i] + offset - truth.point_mm[i]).norm();
  displaced /= 5;
  // An explanation counts when it takes away at least half the error, or all of it
  // above kFailureMm.
  if (std::min(renamed, displaced) > std::max(kFailureMm, *error / 2)) return FailureKind::kOther;
  if (displaced < renamed) return FailureKind::kDisplaced;
  return mirrored <= renamed ? FailureKind::kMirrored : FailureKind::kMisnamed;
}

}  // namespace handtrack::eval
