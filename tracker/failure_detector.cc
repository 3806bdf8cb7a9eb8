#include "tracker/failure_detector.h"

#include <algorithm>

namespace handtrack {
namespace {

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

bool FailureDetector::LooksLost(double sim, double col_self, double iou) const {
  if (iou < options_.min_iou) return true;
  if (options_.max_col > 0 && col_self > options_.max_col) return true;
  if (recent_sim_.size() < 3) return false;
  return sim < options_.sim_ratio * Median(recent_sim_) ||
         iou < Median(recent_iou_) - options_.iou_drop;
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
