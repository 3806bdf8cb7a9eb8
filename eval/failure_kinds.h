// How a failed frame failed, read off its five fingertips against the labels after the
// run (the method never sees this): the fingers named wrong, the hand seen from its
// other side (kMirrored: each tip where the labels have its mirror finger's, thumb <->
// little, index <-> ring) or in another order (kMisnamed: e.g. each finger one place
// over); or the hand's shape right but all of it displaced (kDisplaced: e.g. slid down
// the forearm); or neither (kOther: the pose itself wrong). An explanation (renaming the
// tips, or moving them all by their mean offset from the labels) counts when it at least
// halves the frame's error or brings it to kFailureMm or below; of two, the one with the
// lower error. (A mirrored hand's tips lie only roughly where its mirror fingers' are:
// 30-50 mm off on synthdev's such frames, where the error is about 100.) For any
// method's fingertips, so that trackers can be compared by how they fail.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "datasets/label_text.h"
#include "eval/fingertips.h"

namespace handtrack::eval {

inline constexpr double kFailureMm = 25;  // the paper's Table 1 threshold: failed above it

enum class FailureKind : uint8_t { kNone, kMirrored, kMisnamed, kDisplaced, kOther };
inline constexpr int kNumFailureKinds = 5;
// The kinds of a failed frame, in the order the reports list them.
inline constexpr std::array<FailureKind, 4> kFailedKinds = {
    FailureKind::kMirrored, FailureKind::kMisnamed, FailureKind::kDisplaced, FailureKind::kOther};

std::string_view FailureKindName(FailureKind kind);  // "none", "mirrored", ...
std::optional<FailureKind> FailureKindOf(std::string_view name);

// kNone when the frame did not fail (its mean fingertip error at most kFailureMm) or has
// no valid label; kOther for a failed frame without all five tips labelled.
FailureKind ClassifyFailure(const Fingertips& estimate, const datasets::LabelFrame& truth);

}  // namespace handtrack::eval
