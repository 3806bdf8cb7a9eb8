// The paper's accuracy metric (Sridhar et al. 2014, Sec. 6): per frame, the mean
// Euclidean distance over the valid ones of the five fingertips; per sequence, the mean
// over frames and the % of frames with error below 15, 20, 25, 30 mm; overall, the mean
// over sequences (and, also reported, over all frames).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "datasets/label_text.h"
#include "eval/fingertips.h"

namespace handtrack::eval {

inline constexpr std::array<int, 4> kErrorThresholdsMm = {15, 20, 25, 30};

// Mean fingertip error of one frame; nullopt when the frame has no valid fingertip label.
std::optional<double> FrameFingertipError(const Fingertips& estimate,
                                          const datasets::LabelFrame& truth);

double Median(std::vector<double> values);
double Percentile(std::vector<double> values, double fraction);  // linear interpolation

struct SequenceScore {
  int frames = 0;
  int valid_frames = 0;  // frames with at least one valid fingertip label
  double mean_error_mm = 0;
  std::array<double, 4> pct_below{};  // per kErrorThresholdsMm, % of valid frames
  double frame_ms_median = 0;
  double frame_ms_p95 = 0;
};

// frame_errors: one entry per frame (nullopt = no valid label); frame_ms: one per frame.
SequenceScore ScoreSequence(const std::vector<std::optional<double>>& frame_errors,
                            const std::vector<double>& frame_ms);

struct OverallScore {
  double mean_error_mm = 0;             // mean of the sequences' means
  double mean_error_mm_all_frames = 0;  // mean over every valid frame of every sequence
  double frame_ms_median = 0;
};

OverallScore ScoreOverall(const std::vector<SequenceScore>& sequences,
                          const std::vector<std::vector<std::optional<double>>>& frame_errors,
                          const std::vector<double>& all_frame_ms);

}  // namespace handtrack::eval
