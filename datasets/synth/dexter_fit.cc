#include "datasets/synth/dexter_fit.h"

#include <algorithm>
#include <optional>

#include "datasets/label_text.h"

namespace handtrack::datasets {
namespace {

// Markers that were not annotated, filled in by linear interpolation between the nearest
// annotated frames before and after (held at the ends), so that the subject moves through
// such gaps smoothly instead of being fitted to the few points left.
std::vector<LabelFrame> FillMissingMarkers(const std::vector<LabelFrame>& labels) {
  std::vector<LabelFrame> out = labels;
  const int n = static_cast<int>(labels.size());
  for (int i = 0; i < kNumLabelPoints; ++i) {
    int before = -1;
    for (int f = 0; f < n; ++f) {
      if (labels[f].valid[i]) {
        before = f;
        continue;
      }
      int after = f + 1;
      while (after < n && !labels[after].valid[i]) ++after;
      if (before < 0 && after >= n) continue;  // never annotated: stays missing
      const Eigen::Vector3d& a = labels[before >= 0 ? before : after].point_mm[i];
      const Eigen::Vector3d& b = labels[after < n ? after : before].point_mm[i];
      const double t = (before >= 0 && after < n) ? double(f - before) / (after - before) : 0.0;
      out[f].point_mm[i] = a + t * (b - a);
      out[f].valid[i] = true;
    }
  }
  return out;
}

double MeanResidual(const std::array<Eigen::Vector3d, 6>& fitted, const LabelFrame& labels) {
  double sum = 0;
  int n = 0;
  for (int i = 0; i < kNumLabelPoints; ++i) {
    if (labels.valid[i]) sum += (fitted[i] - labels.point_mm[i]).norm(), ++n;
  }
  return n > 0 ? sum / n : 0;
}

}  // namespace

DexterFit FitDexterSequence(const SubjectHand& subject, const std::filesystem::path& label_file,
                            int max_frames, const LabelIkOptions& ik) {
  const auto all_labels = ReadPos3D(label_file);
  const size_t n = max_frames >= 0 ? std::min(all_labels.size(), static_cast<size_t>(max_frames))
                                   : all_labels.size();
  std::vector<LabelFrame> labels(n);
  for (size_t f = 0; f < n; ++f) labels[f] = ApplyLabelAxes(kDexterLabelAxes, all_labels[f]);
  const std::vector<LabelFrame> targets = FillMissingMarkers(labels);
  DexterFit out;
  std::optional<SubjectPose> previous;
  for (size_t f = 0; f < n; ++f) {
    const LabelIkResult fit = FitLabels(subject, targets[f], previous, ik);
    previous = fit.pose;
    out.poses.push_back(fit.pose);
    if (std::count(fit.at_limit.begin(), fit.at_limit.end(), true) > 0) ++out.frames_at_limit;
    for (int i = 0; i < kNumSubjectDofs; ++i) out.dof_at_limit[i] += fit.at_limit[i];
    if (std::count(labels[f].valid.begin(), labels[f].valid.end(), true) > 0)
      out.residuals_mm.push_back(MeanResidual(fit.surface_points, labels[f]));
  }
  return out;
}

}  // namespace handtrack::datasets
