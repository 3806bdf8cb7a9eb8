// The parts of the result files (report.h) about hands with sides: of a two-hand dataset
// each method's hands scored per side, with the frames where the hands overlap apart
// (hand_scores.h); of a single-hand dataset the side each method tracked.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "eval/evaluation.h"

namespace handtrack::eval {

// Whether any sequence of the run labels two hands.
bool HasTwoHandSequences(const EvalRun& run);

// summary.json, a sequence of a method: {"right": {..score.., "reported_frames",
// "overlap": {...}, "apart": {...}, "overlap_ratio"}, "left": ...}; null for one hand.
nlohmann::json SequenceHandsJson(const SequenceRun& run);

// summary.json, a method's overall: {"right": {"sequences", "mean_error_mm",
// "overlap": {"frames", "mean_error_mm"}, "apart": {...}, "overlap_ratio"}, ...}; null
// when the method ran no two-hand sequence.
nlohmann::json OverallHandsJson(const MethodRun& method);

// report.md's "## Two hands" section: per method, per sequence and hand, the mean error,
// the paper's Table 1 figures and the overlap split, and overall per hand. Empty when no
// sequence labels two hands.
std::string TwoHandsMarkdown(const EvalRun& run);

// The command line's line per method (handtrack eval, score): its mean fingertip error over
// the sequences and over all frames, and for a method that gives two hands a frame each
// hand's mean over the two-hand sequences, since the first figures are of each frame's own
// hand (a two-hand method's right) and alone would hide the left.
std::string MethodSummaryLine(const MethodRun& method);

// report.md's "## Hand side" section: per method that says which hand it tracked, per
// single-hand sequence the labelled side, the side tracked and, for hands.side = auto,
// the sums side_decision compared. Empty when there is nothing to show.
std::string HandSideMarkdown(const EvalRun& run);

}  // namespace handtrack::eval
