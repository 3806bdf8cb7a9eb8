#include "tracker/user_model_fit.h"

#include <cmath>

#include "tracker/silhouette.h"

namespace handtrack {
namespace {

double& Scale(UserScales& s, int i) {
  switch (i) {
    case 0:
      return s.length;
    case 1:
      return s.width;
    case 2:
      return s.depth;
    default:
      return s.sigma;
  }
}

}  // namespace

HandModel MakeHandModel(const UserScales& s) {
  return MakeHandModel(s.length, s.width, s.depth, s.sigma);
}

UserFitResult FitUserModel(const ObjectiveContext& context, const std::vector<uint8_t>& data,
                           const HandPose& start, const TrackerConfig& config) {
  const UserFitOptions& o = config.user_fit;
  UserFitResult best;
  best.theta = start;
  auto score = [&](const UserScales& scales, const HandPose& from) {
    const HandModel model = MakeHandModel(scales);
    ObjectiveContext ctx = context;
    ctx.model = &model;
    ctx.model_self_overlap = ModelSelfOverlap(model, config.objective.collision_sigma_scale);
    const AscentResult r =
        MaximiseObjective(ctx, from, config.optimizer, o.iterations_per_candidate);
    const double score = o.compare_by_energy
                             ? r.terms.total
                             : SilhouetteIoU(ModelSilhouette(model, r.theta, *ctx.camera), data);
    return std::pair{r, score};
  };
  const auto [current, current_score] = score(best.scales, start);
  best.theta = current.theta, best.terms = current.terms, best.score = current_score;
  for (int round = 0; round < o.rounds; ++round) {
    for (int field = 0; field < 4; ++field) {
      const UserScales base = best.scales;
      for (int c = 0; c < o.candidates; ++c) {
        // Rounded so that reports show 0.85, not 0.8500000000000001.
        const double value =
            std::round(1e6 * (o.candidates == 1 ? 0.5 * (o.min_scale + o.max_scale)
                                                : o.min_scale + (o.max_scale - o.min_scale) * c /
                                                                    (o.candidates - 1))) /
            1e6;
        UserScales trial = base;
        Scale(trial, field) = value;
        const auto [r, trial_score] = score(trial, best.theta);
        ++best.evaluations;
        if (trial_score > best.score) {
          best.terms = r.terms, best.theta = r.theta, best.score = trial_score;
          Scale(best.scales, field) = value;
        }
      }
    }
  }
  return best;
}

}  // namespace handtrack
