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
  fn("preprocess.near_mm", &c.preprocess.near_mm);
  fn("preprocess.far_mm", &c.preprocess.far_mm);
  fn("preprocess.median_size", &c.preprocess.median_size);
  fn("quadtree.c_mm", &c.preprocess.quadtree_c_mm);
  fn("quadtree.max_leaf_px", &c.preprocess.max_leaf_px);
  fn("quadtree.min_leaf_px", &c.preprocess.min_leaf_px);
  fn("preprocess.forearm_cut_mm", &c.preprocess.forearm_cut_mm);
  fn("preprocess.component_step_mm", &c.preprocess.component_step_mm);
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
  fn("iterations", &c.optimizer.iterations);
  fn("first_frame_iterations", &c.optimizer.first_frame_iterations);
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
  fn("user_fit.enabled", &c.user_fit.enabled);
  fn("user_fit.min_scale", &c.user_fit.min_scale);
  fn("user_fit.max_scale", &c.user_fit.max_scale);
  fn("user_fit.candidates", &c.user_fit.candidates);
  fn("user_fit.rounds", &c.user_fit.rounds);
  fn("user_fit.iterations_per_candidate", &c.user_fit.iterations_per_candidate);
  fn("user_fit.compare_by_energy", &c.user_fit.compare_by_energy);
  fn("user_fit.frames", &c.user_fit.frames);
  fn("user_fit.frame_spacing", &c.user_fit.frame_spacing);
  fn("recovery.enabled", &c.recovery.enabled);
  fn("recovery.sim_ratio", &c.recovery.sim_ratio);
  fn("recovery.iou_drop", &c.recovery.iou_drop);
  fn("recovery.window", &c.recovery.window);
  fn("recovery.max_col", &c.recovery.max_col);
  fn("recovery.finger_shift_mm", &c.recovery.finger_shift_mm);
  fn("recovery.min_iou", &c.recovery.min_iou);
  fn("recovery.turns", &c.recovery.turns);
  fn("recovery.shifts", &c.recovery.shifts);
  fn("recovery.min_leaf_px", &c.recovery.min_leaf_px);
  fn("recovery.second_look_iterations", &c.recovery.second_look_iterations);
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

std::optional<std::string> TrackerConfig::Check() const {
  auto bad = [](std::string_view key, auto value, std::string_view why) {
    return std::optional<std::string>(fmt::format("config key {} = {}: {}", key, value, why));
  };
  if (hands.count < 1 || hands.count > 2) return bad("hands.count", hands.count, "must be 1 or 2");
  if (!ParseHandSide(hands.side) && hands.side != "auto")
    return bad("hands.side", hands.side, "must be right, left or auto");
  if (hands.side_frames < 1 || hands.side_frames > 1000)
    return bad("hands.side_frames", hands.side_frames, "must be in 1..1000");
  const PreprocessOptions& p = preprocess;
  if (!(p.near_mm >= 0 && p.far_mm > p.near_mm && std::isfinite(p.far_mm)))
    return bad("preprocess.far_mm", p.far_mm, "the range must satisfy 0 <= near_mm < far_mm < inf");
  if (p.median_size < 1 || p.median_size > 7 || p.median_size % 2 == 0)
    return bad("preprocess.median_size", p.median_size, "must be 1, 3, 5 or 7");
  if (!(p.quadtree_c_mm > 0 && std::isfinite(p.quadtree_c_mm)))
    return bad("quadtree.c_mm", p.quadtree_c_mm, "must be a finite positive value");
  if (!(p.component_step_mm >= 0 && std::isfinite(p.component_step_mm)))
    return bad("preprocess.component_step_mm", p.component_step_mm,
               "must be a finite value >= 0 (0 = off)");
  // The largest connected surface is one of the two hands.
  if (hands.count == 2 && p.component_step_mm > 0)
    return bad("preprocess.component_step_mm", p.component_step_mm,
               "must be 0 (off) with hands.count = 2: it keeps only one of the hands");
  auto power_of_two = [](int v) { return v > 0 && (v & (v - 1)) == 0; };
  if (!power_of_two(p.max_leaf_px) || p.max_leaf_px > 256)
    return bad("quadtree.max_leaf_px", p.max_leaf_px, "must be a power of two up to 256");
  if (!power_of_two(p.min_leaf_px) || p.min_leaf_px > p.max_leaf_px)
    return bad("quadtree.min_leaf_px", p.min_leaf_px, "must be a power of two <= max_leaf_px");
  for (size_t i = 0; i < kNumEnergyTerms; ++i) {
    const double v = objective.terms[i].weight;
    if (kEnergyTerms[i].weight_key.empty()) {
      if (v != 1) return bad(kEnergyTerms[i].switch_key, v, "its weight is 1, not configurable");
    } else if (!(v >= 0 && std::isfinite(v))) {
      return bad(kEnergyTerms[i].weight_key, v, "must be a finite value >= 0");
    }
  }
  if (!(objective.dan_near_mm >= 0 && objective.dan_far_mm > objective.dan_near_mm &&
        std::isfinite(objective.dan_far_mm)))
    return bad("dangling.far_mm", objective.dan_far_mm, "must exceed dangling.near_mm >= 0");
  if (!(objective.collision_sigma_scale > 0 && objective.collision_sigma_scale <= 2))
    return bad("collision.sigma_scale", objective.collision_sigma_scale, "must be in (0, 2]");
  if (!(objective.smo_translation_per_mm >= 0 && std::isfinite(objective.smo_translation_per_mm)))
    return bad("smoothness.translation_per_mm", objective.smo_translation_per_mm,
               "must be a finite value >= 0");
  const OptimizerOptions& o = optimizer;
  if (o.iterations < 0 || o.iterations > 1000)
    return bad("iterations", o.iterations, "must be in 0..1000");
  if (o.first_frame_iterations < 0 || o.first_frame_iterations > 10000)
    return bad("first_frame_iterations", o.first_frame_iterations, "must be in 0..10000");
  if (!(o.alpha >= 0 && o.alpha <= 1)) return bad("alpha", o.alpha, "must be in [0, 1]");
  for (auto [key, v] : {std::pair{"step.translation_mm", o.step_translation_mm},
                        {"step.global_rotation_rad", o.step_global_rotation_rad},
                        {"step.finger_rad", o.step_finger_rad}}) {
    if (!(v > 0 && std::isfinite(v))) return bad(key, v, "must be positive");
  }
  if (!(o.step_grow >= 1 && std::isfinite(o.step_grow)))
    return bad("step.grow", o.step_grow, "must be a finite value >= 1");
  if (!(o.step_shrink > 0 && o.step_shrink < 1))
    return bad("step.shrink", o.step_shrink, "must be in (0, 1)");
  if (!(o.carry_floor > 0 && o.carry_floor <= 1))
    return bad("step.carry_floor", o.carry_floor, "must be in (0, 1]");
  const UserFitOptions& u = user_fit;
  if (!(u.min_scale > 0 && u.min_scale < 10))
    return bad("user_fit.min_scale", u.min_scale, "must be in (0, 10)");
  if (!(u.max_scale >= u.min_scale && u.max_scale < 10))
    return bad("user_fit.max_scale", u.max_scale, "must be in [user_fit.min_scale, 10)");
  if (u.candidates < 1 || u.candidates > 101)
    return bad("user_fit.candidates", u.candidates, "must be in 1..101");
  if (u.rounds < 0 || u.rounds > 10) return bad("user_fit.rounds", u.rounds, "must be in 0..10");
  if (u.frames < 1 || u.frames > 20) return bad("user_fit.frames", u.frames, "must be in 1..20");
  if (u.frame_spacing < 1 || u.frame_spacing > 1000)
    return bad("user_fit.frame_spacing", u.frame_spacing, "must be in 1..1000");
  if (u.iterations_per_candidate < 0 || u.iterations_per_candidate > 1000)
    return bad("user_fit.iterations_per_candidate", u.iterations_per_candidate,
               "must be in 0..1000");
  if (!(recovery.sim_ratio >= 0 && recovery.sim_ratio <= 1))
    return bad("recovery.sim_ratio", recovery.sim_ratio, "must be in [0, 1]");
  if (!(recovery.iou_drop >= 0 && recovery.iou_drop <= 1))
    return bad("recovery.iou_drop", recovery.iou_drop, "must be in [0, 1]");
  if (recovery.window < 3 || recovery.window > 1000)
    return bad("recovery.window", recovery.window, "must be in 3..1000");
  if (!(recovery.max_col >= 0 && recovery.max_col <= 1))
    return bad("recovery.max_col", recovery.max_col, "must be in [0, 1]");
  if (!(recovery.finger_shift_mm >= 0 && recovery.finger_shift_mm <= 100))
    return bad("recovery.finger_shift_mm", recovery.finger_shift_mm, "must be in [0, 100]");
  if (!(recovery.min_iou >= 0 && recovery.min_iou <= 1))
    return bad("recovery.min_iou", recovery.min_iou, "must be in [0, 1]");
  if (recovery.turns < 1 || recovery.turns > kMaxHypothesisTurns)
    return bad("recovery.turns", recovery.turns,
               fmt::format("must be in 1..{}", kMaxHypothesisTurns));
  if (recovery.shifts < 1 || recovery.shifts > kMaxHypothesisShifts)
    return bad("recovery.shifts", recovery.shifts,
               fmt::format("must be in 1..{}", kMaxHypothesisShifts));
  if (recovery.second_look_iterations < 0 || recovery.second_look_iterations > 1000)
    return bad("recovery.second_look_iterations", recovery.second_look_iterations,
               "must be in 0..1000");
  if (!power_of_two(recovery.min_leaf_px) || recovery.min_leaf_px < p.min_leaf_px ||
      recovery.min_leaf_px > p.max_leaf_px)
    return bad("recovery.min_leaf_px", recovery.min_leaf_px,
               "must be a power of two from quadtree.min_leaf_px to quadtree.max_leaf_px");
  return std::nullopt;
}

}  // namespace handtrack
