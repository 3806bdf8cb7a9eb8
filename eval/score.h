// Scoring predictions that another program wrote (handtrack score): the labels of a
// dataset (datasets/sequence_labels.h: depth not needed) against prediction files in the
// prediction format (datasets/prediction_text.h), with the evaluation's metric. The
// result is an EvalRun with one method, for the evaluation's writers (eval/report.h): the
// same tables, summary.json schema and report as `handtrack eval`.
//
// A sequence's predictions are one of (as the labels' side folders, hand_labels.h):
//
//   <pred>/<sequence>.txt        one hand that does not say its side: scored against the
//                                single-hand labels (of two hands the right one's)
//   <pred>/right/<sequence>.txt  a right hand, and/or
//   <pred>/left/<sequence>.txt   a left hand: each against its side's labels, both as a
//                                two-hand method (each hand scored, overlap apart)
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "datasets/label_axes.h"
#include "eval/evaluation.h"

namespace handtrack::eval {

inline constexpr std::array<int, 5> kDefaultTipJoints = {1, 2, 3, 4, 5};

struct ScoreOptions {
  std::filesystem::path data_dir;      // the labels: Dexter 1 layout or a flat folder
  std::filesystem::path pred_dir;      // <pred_dir>/[right/|left/]<sequence>.txt
  std::string name;                    // the method's name; empty: pred_dir's folder name
  std::vector<std::string> sequences;  // empty: every sequence of data_dir
  std::optional<datasets::LabelAxes> label_axes;  // the labels' axes when there is no depth
  // 1-based joint indices of the thumb, index, middle, ring and little fingertip.
  std::array<int, 5> tips_1based = kDefaultTipJoints;
  // The predictions' axes relative to the labels (after label_axes): applied to them.
  datasets::LabelAxes pred_axes = datasets::LabelAxes::kAsIs;
  std::filesystem::path source_dir;  // source tree, for the git revision

  // Throws std::invalid_argument naming the option and the problem.
  void Check() const;
};

// "8,24,20,16,12" -> {8, 24, 20, 16, 12}; nullopt unless five integers >= 1.
std::optional<std::array<int, 5>> ParseTipJoints(const std::string& text);

// Reads the labels and the predictions and scores them. Warnings (in the run's
// SequenceInfo, not errors): a sequence with fewer prediction lines than label frames (the
// frames left unscored are named, and left out of the score); a prediction file with no
// sequence in the dataset. Throws DataError naming the file and line for a prediction
// file that is missing, has more lines than the sequence has frames, or a bad line; for a
// sequence with both a <sequence>.txt and a side folder's, or a right and a left file of
// different lengths, naming both.
EvalRun ScorePredictions(const ScoreOptions& options);

}  // namespace handtrack::eval
