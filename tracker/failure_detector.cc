#include "tracker/failure_detector.h"

#include <algorithm>

namespace handtrack {
namespace {

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

std::string_view AlarmName(AlarmBit bit) {
  switch (bit) {
    case kAlarmMinIou:
      return "min_iou";
    case kAlarmCol:
      return "col";
    case kAlarmSim:
      return "sim";
    case kAlarmIouDrop:
      return "iou_drop";
  }
  return "";
}

std::string AlarmNames(uint8_t alarms) {
  std::string names;
  for (const AlarmBit bit : kAlarmBits) {
    if (!(alarms & bit)) continue;
    if (!names.empty()) names += '+';
    names += AlarmName(bit);
  }
  return names;
}

uint8_t FailureDetector::Alarms(double sim, double col_self, double iou) const {
  uint8_t alarms = 0;
  if (iou < options_.min_iou) alarms |= kAlarmMinIou;
  if (options_.max_col > 0 && col_self > options_.max_col) alarms |= kAlarmCol;
  if (recent_sim_.size() < 3) return alarms;
  if (sim < options_.sim_ratio * Median(recent_sim_)) alarms |= kAlarmSim;
  if (iou < Median(recent_iou_) - options_.iou_drop) alarms |= kAlarmIouDrop;
  return alarms;
}

void FailureDetector::Remember(double sim, double iou) {
  recent_sim_.push_back(sim);
  recent_iou_.push_back(iou);
  if (recent_sim_.size() > static_cast<size_t>(options_.window)) {
    recent_sim_.erase(recent_sim_.begin());
    recent_iou_.erase(recent_iou_.begin());
  }
}

}  // namespace handtrack
