// Whether a tracked frame looks lost, from the tracker's own signals (the recovery.*
// triggers of RecoveryOptions): its E_sim fell below sim_ratio times its median over the
// last `window` remembered frames, or its silhouette IoU fell more than iou_drop below
// its median there, or the IoU is below min_iou whatever the history, or E_col of the
// hand's own fingers is above max_col (0 = off). The two medians need 3 frames.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tracker/tracker_config.h"

namespace handtrack {

// The triggers, as bits of a frame's alarms (FrameDiagnostics::alarms).
enum AlarmBit : uint8_t {
  kAlarmMinIou = 1,   // IoU < min_iou
  kAlarmCol = 2,      // E_col of its own fingers > max_col
  kAlarmSim = 4,      // E_sim < sim_ratio x its median
  kAlarmIouDrop = 8,  // IoU < its median - iou_drop
};
inline constexpr std::array<AlarmBit, 4> kAlarmBits = {kAlarmMinIou, kAlarmCol, kAlarmSim,
                                                       kAlarmIouDrop};

// A trigger's name: "min_iou", "col", "sim" or "iou_drop".
std::string_view AlarmName(AlarmBit bit);
// The triggers of `alarms` by name, joined by "+" in kAlarmBits' order; empty when none.
std::string AlarmNames(uint8_t alarms);

class FailureDetector {
 public:
  explicit FailureDetector(const RecoveryOptions& options) : options_(options) {}

  // sim: the frame's E_sim; col_self: E_col of its own fingers (ObjectiveTerms::col_self);
  // iou: its silhouette IoU.
  // The triggers that fire (AlarmBit), 0 when the frame does not look lost.
  uint8_t Alarms(double sim, double col_self, double iou) const;
  // A tracked frame the next ones are compared with (the oldest beyond `window` dropped).
  void Remember(double sim, double iou);
  // Forgets them all (the model changed: the medians were of the old one).
  void Clear() { recent_sim_.clear(), recent_iou_.clear(); }

 private:
  RecoveryOptions options_;
  std::vector<double> recent_sim_;  // E_sim of the remembered frames, oldest first
  std::vector<double> recent_iou_;  // and their silhouette IoU
};

}  // namespace handtrack
