#include "tracker/tracker_config.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "tracker/hand_side.h"

namespace handtrack {

void ForEachConfigField(TrackerConfig& c,
                        const std::function<void(std::string_view, ConfigValue)>& fn) {
  fn("hands.count", &c.hands.count);
  fn("hands.side", &c.hands.side);
  fn("hands.side_frames", &c.hands.side_frames);
  fn("hands.occlusion", &c.hands.occlusion);
  fn("held.radius_mm", &c.held.radius_mm);
  fn("held.front_mm", &c.held.front_mm);
  fn("held.min_area_mm2", &c.held.min_area_mm2);
  fn("held.min_iou", &c.held.min_iou);
  fn("preprocess.near_mm", &c.preprocess.near_mm);
  fn("preprocess.far_mm", &c.preprocess.far_mm);
  fn("preprocess.median_size", &c.preprocess.median_size);
  fn("quadtree.c_mm", &c.preprocess.quadtree_c_mm);
  fn("quadtree.max_leaf_px", &c.preprocess.max_leaf_px);
  fn("quadtree.first_frame_max_leaf_px", &c.preprocess.first_frame_max_leaf_px);
  fn("quadtree.min_leaf_px", &c.preprocess.min_leaf_px);
  fn("preprocess.forearm_cut_mm", &c.preprocess.forearm_cut_mm);
  fn("preprocess.component_step_mm", &c.preprocess.component_step_mm);
  fn("preprocess.jitter_mm", &c.preprocess.jitter_mm);
  fn("preprocess.jitter_seed", &c.preprocess.jitter_seed);
  // The terms' switches, then their weights, from the table (energy_terms.h).
  for (size_t i = 0; i < kNumEnergyTerms; ++i)
    fn(kEnergyTerms[i].switch_key, &c.objective.terms[i].on);
  fn("sim.clamp", &c.objective.sim_clamp);
  fn("sim.model_self_term", &c.objective.sim_model_self_term);
  for (size_t i = 0; i < kNumEnergyTerms; ++i)
    if (!kEnergyTerms[i].weight_key.empty())
      fn(kEnergyTerms[i].weight_key, &c.objective.terms[i].weight);
  fn("collision.sigma_scale", &c.objective.collision_sigma_scale);
  fn("dangling.near_mm", &c.objective.dan_near_mm);
  fn("dangling.far_mm", &c.objective.dan_far_mm);
  fn("smoothness.translation_per_mm", &c.objective.smo_translation_per_mm);
  fn("tip.candidates", &c.objective.tip_candidates);
  fn("tip.min_geodesic_mm", &c.objective.tip_min_geodesic_mm);
  fn("tip.explained_mm", &c.objective.tip_explained_mm);
  fn("tip.reach_mm", &c.objective.tip_reach_mm);
  fn("iterations", &c.optimizer.iterations);
  fn("first_frame_iterations", &c.optimizer.first_frame_iterations);
  fn("max_iterations", &c.optimizer.max_iterations);
  fn("converge_tol", &c.optimizer.converge_tol);
  fn("alpha", &c.optimizer.alpha);
  fn("init.palm_away", &c.optimizer.palm_away_hypotheses);
  fn("init.wrong_start", &c.optimizer.wrong_start);
  fn("step.translation_mm", &c.optimizer.step_translation_mm);
  fn("step.global_rotation_rad", &c.optimizer.step_global_rotation_rad);
  fn("step.finger_rad", &c.optimizer.step_finger_rad);
  fn("step.per_parameter", &c.optimizer.per_parameter_steps);
  fn("step.grow", &c.optimizer.step_grow);
  fn("step.shrink", &c.optimizer.step_shrink);
  fn("step.carry", &c.optimizer.carry_steps);
  fn("step.carry_floor", &c.optimizer.carry_floor);
  fn("step.lbfgs_memory", &c.optimizer.lbfgs_memory);
  fn("step.lbfgs_max_step", &c.optimizer.lbfgs_max_step);
  fn("user_fit.enabled", &c.user_fit.enabled);
  fn("user_fit.min_scale", &c.user_fit.min_scale);
  fn("user_fit.max_scale", &c.user_fit.max_scale);
  fn("user_fit.candidates", &c.user_fit.candidates);
  fn("user_fit.rounds", &c.user_fit.rounds);
  fn("user_fit.iterations_per_candidate", &c.user_fit.iterations_per_candidate);
  fn("user_fit.compare_by_energy", &c.user_fit.compare_by_energy);
  fn("user_fit.finger_length", &c.user_fit.finger_length);
  fn("user_fit.frames", &c.user_fit.frames);
  fn("user_fit.frame_spacing", &c.user_fit.frame_spacing);
  fn("user_fit.refit_if_never_tracked", &c.user_fit.refit_if_never_tracked);
  fn("recovery.enabled", &c.recovery.enabled);
  fn("recovery.sim_ratio", &c.recovery.sim_ratio);
  fn("recovery.iou_drop", &c.recovery.iou_drop);
  fn("recovery.window", &c.recovery.window);
  fn("recovery.max_col", &c.recovery.max_col);
  fn("recovery.finger_shift_mm", &c.recovery.finger_shift_mm);
  fn("recovery.last_good", &c.recovery.last_good);
  fn("recovery.min_iou", &c.recovery.min_iou);
  fn("recovery.turns", &c.recovery.turns);
  fn("recovery.shifts", &c.recovery.shifts);
  fn("recovery.min_leaf_px", &c.recovery.min_leaf_px);
  fn("recovery.second_look_iterations", &c.recovery.second_look_iterations);
  fn("recovery.race_iterations", &c.recovery.race_iterations);
  fn("recovery.race_keep", &c.recovery.race_keep);
}

bool SetConfigField(TrackerConfig& config, std::string_view key, std::string_view text) {
  bool found = false;
  ForEachConfigField(config, [&](std::string_view k, ConfigValue v) {
    if (k != key) return;
    found = true;
    const std::string s(text);
    auto fail = [&] {
      throw std::invalid_argument(fmt::format("config key {}: cannot parse value '{}'", key, s));
    };
    if (auto* b = std::get_if<bool*>(&v)) {
      if (s == "true" || s == "1")
        **b = true;
      else if (s == "false" || s == "0")
        **b = false;
      else
        fail();
    } else if (auto* i = std::get_if<int*>(&v)) {
      int parsed = 0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), parsed);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size()) fail();
      **i = parsed;
    } else if (auto* str = std::get_if<std::string*>(&v)) {
      **str = s;
    } else if (auto* d = std::get_if<double*>(&v)) {
      size_t used = 0;
      double parsed = 0;
      try {
        parsed = std::stod(s, &used);
      } catch (const std::exception&) {
        fail();
      }
      if (used != s.size()) fail();
      **d = parsed;
    }
  });
  return found;
}

namespace {

// "config key <key> = <value>: <why>".
template <typename T>
std::optional<std::string> Bad(std::string_view key, const T& value, std::string_view why) {
  return fmt::format("config key {} = {}: {}", key, value, why);
}

bool PowerOfTwo(int v) { return v > 0 && (v & (v - 1)) == 0; }

}  // namespace

std::optional<std::string> HandsOptions::Check() const {
  if (count < 1 || count > 2) return Bad("hands.count", count, "must be 1 or 2");
  if (!ParseHandSide(side) && side != "auto")
    return Bad("hands.side", side, "must be right, left or auto");
  if (side_frames < 1 || side_frames > 1000)
    return Bad("hands.side_frames", side_frames, "must be in 1..1000");
  return std::nullopt;
}

std::optional<std::string> HeldObjectOptions::Check() const {
  if (!(radius_mm >= 0 && radius_mm <= 1000))
    return Bad("held.radius_mm", radius_mm, "must be in [0, 1000]");
  if (!(front_mm >= 0 && front_mm <= 1000))
    return Bad("held.front_mm", front_mm, "must be in [0, 1000]");
  if (!(min_area_mm2 >= 0 && min_area_mm2 <= 1e6))
    return Bad("held.min_area_mm2", min_area_mm2, "must be in [0, 1e6]");
  if (!(min_iou >= 0 && min_iou <= 1)) return Bad("held.min_iou", min_iou, "must be in [0, 1]");
  return std::nullopt;
}

std::optional<std::string> PreprocessOptions::Check() const {
  if (!(near_mm >= 0 && far_mm > near_mm && std::isfinite(far_mm)))
    return Bad("preprocess.far_mm", far_mm, "the range must satisfy 0 <= near_mm < far_mm < inf");
  if (median_size < 1 || median_size > 7 || median_size % 2 == 0)
    return Bad("preprocess.median_size", median_size, "must be 1, 3, 5 or 7");
  if (!(quadtree_c_mm > 0 && std::isfinite(quadtree_c_mm)))
    return Bad("quadtree.c_mm", quadtree_c_mm, "must be a finite positive value");
  if (!(component_step_mm >= 0 && std::isfinite(component_step_mm)))
    return Bad("preprocess.component_step_mm", component_step_mm,
               "must be a finite value >= 0 (0 = off)");
  if (!(jitter_mm >= 0 && jitter_mm <= 10))
    return Bad("preprocess.jitter_mm", jitter_mm, "must be in [0, 10] (0 = off)");
  if (!PowerOfTwo(max_leaf_px) || max_leaf_px > 256)
    return Bad("quadtree.max_leaf_px", max_leaf_px, "must be a power of two up to 256");
  if (!PowerOfTwo(min_leaf_px) || min_leaf_px > max_leaf_px)
    return Bad("quadtree.min_leaf_px", min_leaf_px, "must be a power of two <= max_leaf_px");
  if (first_frame_max_leaf_px != 0 &&
      (!PowerOfTwo(first_frame_max_leaf_px) || first_frame_max_leaf_px > 256 ||
       first_frame_max_leaf_px < min_leaf_px))
    return Bad("quadtree.first_frame_max_leaf_px", first_frame_max_leaf_px,
               "must be 0 (= max_leaf_px) or a power of two from min_leaf_px up to 256");
  return std::nullopt;
}

std::optional<std::string> ObjectiveOptions::Check() const {
  for (size_t i = 0; i < kNumEnergyTerms; ++i) {
    const double v = terms[i].weight;
    if (kEnergyTerms[i].weight_key.empty()) {
      if (v != 1) return Bad(kEnergyTerms[i].switch_key, v, "its weight is 1, not configurable");
    } else if (!(v >= 0 && std::isfinite(v))) {
      return Bad(kEnergyTerms[i].weight_key, v, "must be a finite value >= 0");
    }
  }
  if (!(dan_near_mm >= 0 && dan_far_mm > dan_near_mm && std::isfinite(dan_far_mm)))
    return Bad("dangling.far_mm", dan_far_mm, "must exceed dangling.near_mm >= 0");
  if (!(collision_sigma_scale > 0 && collision_sigma_scale <= 2))
    return Bad("collision.sigma_scale", collision_sigma_scale, "must be in (0, 2]");
  if (!(smo_translation_per_mm >= 0 && std::isfinite(smo_translation_per_mm)))
    return Bad("smoothness.translation_per_mm", smo_translation_per_mm,
               "must be a finite value >= 0");
  if (tip_candidates < 1 || tip_candidates > 20)
    return Bad("tip.candidates", tip_candidates, "must be in 1..20");
  for (auto [key, v] : {std::pair{"tip.min_geodesic_mm", tip_min_geodesic_mm},
                        {"tip.explained_mm", tip_explained_mm}})
    if (!(v >= 0 && std::isfinite(v))) return Bad(key, v, "must be a finite value >= 0");
  if (!(tip_reach_mm > 0 && std::isfinite(tip_reach_mm)))
    return Bad("tip.reach_mm", tip_reach_mm, "must be a finite value > 0");
  return std::nullopt;
}

std::optional<std::string> OptimizerOptions::Check() const {
  if (iterations < 0 || iterations > 1000)
    return Bad("iterations", iterations, "must be in 0..1000");
  if (first_frame_iterations < 0 || first_frame_iterations > 10000)
    return Bad("first_frame_iterations", first_frame_iterations, "must be in 0..10000");
  if (max_iterations < 0 || max_iterations > 1000)
    return Bad("max_iterations", max_iterations, "must be in 0..1000");
  if (!(converge_tol >= 0 && std::isfinite(converge_tol)))
    return Bad("converge_tol", converge_tol, "must be a finite value >= 0");
  if (!(alpha >= 0 && alpha <= 1)) return Bad("alpha", alpha, "must be in [0, 1]");
  for (auto [key, v] : {std::pair{"step.translation_mm", step_translation_mm},
                        {"step.global_rotation_rad", step_global_rotation_rad},
                        {"step.finger_rad", step_finger_rad}}) {
    if (!(v > 0 && std::isfinite(v))) return Bad(key, v, "must be positive");
  }
  if (!(step_grow >= 1 && std::isfinite(step_grow)))
    return Bad("step.grow", step_grow, "must be a finite value >= 1");
  if (!(step_shrink > 0 && step_shrink < 1))
    return Bad("step.shrink", step_shrink, "must be in (0, 1)");
  if (!(carry_floor > 0 && carry_floor <= 1))
    return Bad("step.carry_floor", carry_floor, "must be in (0, 1]");
  if (lbfgs_memory < 0 || lbfgs_memory > 50)
    return Bad("step.lbfgs_memory", lbfgs_memory, "must be in 0..50 (0 = off)");
  if (!(lbfgs_max_step > 0 && std::isfinite(lbfgs_max_step)))
    return Bad("step.lbfgs_max_step", lbfgs_max_step, "must be a finite value > 0");
  return std::nullopt;
}

std::optional<std::string> UserFitOptions::Check() const {
  if (!(min_scale > 0 && min_scale < 10))
    return Bad("user_fit.min_scale", min_scale, "must be in (0, 10)");
  if (!(max_scale >= min_scale && max_scale < 10))
    return Bad("user_fit.max_scale", max_scale, "must be in [user_fit.min_scale, 10)");
  if (candidates < 1 || candidates > 101)
    return Bad("user_fit.candidates", candidates, "must be in 1..101");
  if (rounds < 0 || rounds > 10) return Bad("user_fit.rounds", rounds, "must be in 0..10");
  if (frames < 1 || frames > 20) return Bad("user_fit.frames", frames, "must be in 1..20");
  if (frame_spacing < 1 || frame_spacing > 1000)
    return Bad("user_fit.frame_spacing", frame_spacing, "must be in 1..1000");
  if (iterations_per_candidate < 0 || iterations_per_candidate > 1000)
    return Bad("user_fit.iterations_per_candidate", iterations_per_candidate, "must be in 0..1000");
  return std::nullopt;
}

std::optional<std::string> RecoveryOptions::Check() const {
  if (!(sim_ratio >= 0 && sim_ratio <= 1))
    return Bad("recovery.sim_ratio", sim_ratio, "must be in [0, 1]");
  if (!(iou_drop >= 0 && iou_drop <= 1))
    return Bad("recovery.iou_drop", iou_drop, "must be in [0, 1]");
  if (window < 3 || window > 1000) return Bad("recovery.window", window, "must be in 3..1000");
  if (!(max_col >= 0 && max_col <= 1)) return Bad("recovery.max_col", max_col, "must be in [0, 1]");
  if (!(finger_shift_mm >= 0 && finger_shift_mm <= 100))
    return Bad("recovery.finger_shift_mm", finger_shift_mm, "must be in [0, 100]");
  if (!(min_iou >= 0 && min_iou <= 1)) return Bad("recovery.min_iou", min_iou, "must be in [0, 1]");
  if (turns < 1 || turns > kMaxHypothesisTurns)
    return Bad("recovery.turns", turns, fmt::format("must be in 1..{}", kMaxHypothesisTurns));
  if (shifts < 1 || shifts > kMaxHypothesisShifts)
    return Bad("recovery.shifts", shifts, fmt::format("must be in 1..{}", kMaxHypothesisShifts));
  if (second_look_iterations < 0 || second_look_iterations > 1000)
    return Bad("recovery.second_look_iterations", second_look_iterations, "must be in 0..1000");
  if (!PowerOfTwo(min_leaf_px))
    return Bad("recovery.min_leaf_px", min_leaf_px, "must be a power of two");
  if (race_iterations < 0) return Bad("recovery.race_iterations", race_iterations, "must be >= 0");
  if (race_keep < 1) return Bad("recovery.race_keep", race_keep, "must be >= 1");
  return std::nullopt;
}

std::optional<std::string> TrackerConfig::Check() const {
  for (auto e : {hands.Check(), preprocess.Check(), objective.Check(), optimizer.Check(),
                 user_fit.Check(), recovery.Check(), held.Check()})
    if (e) return e;
  // Across the structs.
  // The largest connected surface is one of the two hands.
  if (hands.count == 2 && preprocess.component_step_mm > 0)
    return Bad("preprocess.component_step_mm", preprocess.component_step_mm,
               "must be 0 (off) with hands.count = 2: it keeps only one of the hands");
  if (recovery.min_leaf_px < preprocess.min_leaf_px ||
      recovery.min_leaf_px > preprocess.max_leaf_px)
    return Bad("recovery.min_leaf_px", recovery.min_leaf_px,
               "must be a power of two from quadtree.min_leaf_px to quadtree.max_leaf_px");
  return std::nullopt;
}

}  // namespace handtrack
