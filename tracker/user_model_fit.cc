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
    case 3:
      return s.sigma;
    default:
      return s.fingers;
  }
}

}  // namespace

HandModel MakeHandModel(const UserScales& s) {
  return MakeHandModel(s.length, s.width, s.depth, s.sigma, s.side, s.fingers);
}

UserFitResult FitUserModel(const ObjectiveContext& context, const std::vector<UserFitFrame>& frames,
                           const UserScales& start, const TrackerConfig& config) {
  const UserFitOptions& o = config.user_fit;
  struct Trial {
    std::vector<HandPose> thetas;
    ObjectiveTerms terms;
    double score = 0;
  };
  auto score = [&](const UserScales& scales, const std::vector<HandPose>& from) {
    const HandModel model = MakeHandModel(scales);
    ObjectiveContext ctx = context;
    ctx.model = &model;
    ctx.model_self_overlap = ModelSelfOverlap(model, config.objective.collision_sigma_scale);
    ctx.previous.reset(), ctx.previous2.reset();
    Trial t;
    for (size_t i = 0; i < frames.size(); ++i) {
      ctx.image = &frames[i].image;
      const AscentResult r =
          MaximiseObjective(ctx, from[i], config.optimizer, o.iterations_per_candidate);
      t.thetas.push_back(r.theta);
      t.terms = r.terms;
      t.score += o.compare_by_energy
                     ? r.terms.total
                     : ModelSilhouetteIoU(model, r.theta, *ctx.camera, frames[i].data_silhouette);
    }
    t.score /= static_cast<double>(frames.size());
    return t;
  };
  UserFitResult best;
  best.scales = start;
  std::vector<HandPose> starts;
  for (const UserFitFrame& f : frames) starts.push_back(f.theta);
  Trial current = score(best.scales, starts);
  best.thetas = current.thetas, best.terms = current.terms, best.score = current.score;
  for (int round = 0; round < o.rounds; ++round) {
    for (int field = 0; field < (o.finger_length ? 5 : 4); ++field) {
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
        const Trial t = score(trial, best.thetas);
        ++best.evaluations;
        if (t.score > best.score) {
          best.terms = t.terms, best.thetas = t.thetas, best.score = t.score;
          Scale(best.scales, field) = value;
        }
      }
    }
  }
  return best;
}

}  // namespace handtrack
