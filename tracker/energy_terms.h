// The terms of E (objective.h) as one table, kEnergyTerms: each term's key, its config
// keys (terms.<key> switches it, weights.<key> weighs it), its default weight and the
// function that evaluates it. The config (tracker_config.h), the objective's total and
// gradient (objective.cc) and the ablation (eval/batch.cc) all follow the table, and a
// term that is switched off is not evaluated (its value is 0).
//
// Adding a term: its own file, <name>_term.cc, defining a TermFunction (term_input.h says
// what it is given), declared here; its row in kEnergyTerms; and its test.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace handtrack {

struct TermInput;       // term_input.h
struct TermGradient;    // term_input.h
struct ObjectiveTerms;  // objective.h

// A term's value at the input's pose. With a gradient (not null), it adds `factor` times
// the term's derivative to it (factor: the term's signed weight in E, +1 for E_sim, -w for
// a penalty). `out` takes what a term reports besides its value (E_col: col_self).
using TermFunction = double (*)(const TermInput& input, double factor, TermGradient* gradient,
                                ObjectiveTerms& out);

struct EnergyTerm {
  std::string_view key;         // "sim": the ablation's name for it
  std::string_view switch_key;  // "terms.<key>"
  std::string_view weight_key;  // "weights.<key>"; empty: weight 1, not a config key (E_sim)
  double default_weight;
  TermFunction evaluate;
};

// The paper's five terms, one file each: similarity_term.cc, collision_term.cc,
// dangling_term.cc, limit_term.cc, smoothness_term.cc.
double SimilarityTerm(const TermInput&, double, TermGradient*, ObjectiveTerms&);
double CollisionTerm(const TermInput&, double, TermGradient*, ObjectiveTerms&);
double DanglingTerm(const TermInput&, double, TermGradient*, ObjectiveTerms&);
double LimitTerm(const TermInput&, double, TermGradient*, ObjectiveTerms&);
double SmoothnessTerm(const TermInput&, double, TermGradient*, ObjectiveTerms&);
// Not the paper's: fingertip candidates found in the data pull the model's fingertips
// (tip_term.cc; paper.json switches it off).
double TipTerm(const TermInput&, double, TermGradient*, ObjectiveTerms&);

// E = E_sim - w_c E_col - w_d E_dan - w_l E_lim - w_s E_smo - w_t E_tip, with the paper's
// weights (and w_t 0.1: on synthdev's four draws x 2 jitter seeds 10.49 mm against 10.94,
// without recovery 14.94 against 19.88; README, The tracker);
// evaluated, and summed, in this order.
inline constexpr std::array<EnergyTerm, 6> kEnergyTerms = {{
    {"sim", "terms.sim", "", 1.0, &SimilarityTerm},
    {"col", "terms.col", "weights.col", 1.0, &CollisionTerm},
    {"dan", "terms.dan", "weights.dan", 0.1, &DanglingTerm},
    {"lim", "terms.lim", "weights.lim", 0.2, &LimitTerm},
    {"smo", "terms.smo", "weights.smo", 1.0, &SmoothnessTerm},
    {"tip", "terms.tip", "weights.tip", 0.1, &TipTerm},
}};
inline constexpr size_t kNumEnergyTerms = kEnergyTerms.size();

// The index of the term with this key in kEnergyTerms; kNumEnergyTerms when there is none.
constexpr size_t TermIndex(std::string_view key) {
  for (size_t i = 0; i < kNumEnergyTerms; ++i)
    if (kEnergyTerms[i].key == key) return i;
  return kNumEnergyTerms;
}
// The terms the tracker itself reads (its failure detector, the side decision).
inline constexpr size_t kSimTerm = TermIndex("sim");
inline constexpr size_t kColTerm = TermIndex("col");

// A term's switch and weight (ObjectiveOptions::terms).
struct TermSetting {
  bool on = true;
  double weight = 1;
};
constexpr std::array<TermSetting, kNumEnergyTerms> DefaultTermSettings() {
  std::array<TermSetting, kNumEnergyTerms> settings{};
  for (size_t i = 0; i < kNumEnergyTerms; ++i) settings[i] = {true, kEnergyTerms[i].default_weight};
  return settings;
}

}  // namespace handtrack
