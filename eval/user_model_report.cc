#include "eval/user_model_report.h"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <sstream>
#include <vector>

#include "tracker/hand_measurements.h"

namespace handtrack::eval {
namespace {

// One hand of one sequence: the subject's measurements and the model fitted to it.
struct FittedHand {
  std::string sequence, side;  // side empty for a single-hand sequence
  std::string subject;
  const nlohmann::json* truth = nullptr;
  const nlohmann::json* model = nullptr;
};

// The subject id a synth_info.json gives a sequence's hand ("" when it gives none): a
// single-hand sequence's "subject", a two-hand one's "hands"/<side>/"subject".
std::string SubjectOf(const nlohmann::json& info, const std::string& sequence,
                      const std::string& side) {
  if (!info.contains("sequences") || !info["sequences"].is_object() ||
      !info["sequences"].contains(sequence))
    return "";
  const nlohmann::json& s = info["sequences"][sequence];
  const nlohmann::json* hand = &s;
  if (!side.empty()) {
    if (!s.contains("hands") || !s["hands"].contains(side)) return "";
    hand = &s["hands"][side];
  }
  if (!hand->contains("subject") || !(*hand)["subject"].is_number_integer()) return "";
  return std::to_string((*hand)["subject"].get<int>());
}

// fn(sequence, side, info) for each hand of each sequence of a method: a two-hand
// sequence's info.hands.<side>, a single-hand one's info with side "".
template <typename Fn>
void ForEachHandInfo(const MethodRun& method, Fn fn) {
  for (const SequenceRun& s : method.sequences) {
    if (!s.info.is_object()) continue;
    if (s.info.contains("hands")) {
      for (const auto& [side, hand_info] : s.info["hands"].items()) fn(s.name, side, hand_info);
    } else {
      fn(s.name, "", s.info);
    }
  }
}

std::vector<FittedHand> FittedHands(const EvalRun& run, const MethodRun& method) {
  std::vector<FittedHand> out;
  const nlohmann::json& info = run.dataset_info;
  if (!info.contains("subjects") || !info["subjects"].is_object()) return out;
  auto add = [&](const std::string& sequence, const std::string& side,
                 const nlohmann::json& hand_info) {
    if (!hand_info.contains("user_model")) return;
    const std::string subject = SubjectOf(info, sequence, side);
    if (subject.empty() || !info["subjects"].contains(subject)) return;
    out.push_back({sequence, side, subject, &info["subjects"][subject], &hand_info["user_model"]});
  };
  ForEachHandInfo(method, add);
  return out;
}

// The model's error in % of the subject's measurement; nullopt without both as numbers.
std::optional<double> ErrorPct(const FittedHand& h, const char* key) {
  if (!h.truth->contains(key) || !h.model->contains(key) || !(*h.truth)[key].is_number() ||
      !(*h.model)[key].is_number())
    return std::nullopt;
  const double truth = (*h.truth)[key].get<double>(), model = (*h.model)[key].get<double>();
  if (!(truth > 0)) return std::nullopt;
  return 100 * (model - truth) / truth;
}

}  // namespace

nlohmann::json UserModelJson(const UserScales& scales) {
  const HandMeasurements m = MeasureHandModel(MakeHandModel(scales));
  const double mm[] = {m.hand_length_mm, m.palm_length_mm, m.palm_width_mm, m.finger_thickness_mm};
  nlohmann::json j = nlohmann::json::object();
  for (size_t i = 0; i < std::size(kHandMeasurementKeys); ++i) j[kHandMeasurementKeys[i]] = mm[i];
  return j;
}

nlohmann::json UserModelErrorJson(const EvalRun& run, const MethodRun& method) {
  const std::vector<FittedHand> hands = FittedHands(run, method);
  if (hands.empty()) return nullptr;
  nlohmann::json j = nlohmann::json::object();
  for (const char* key : kHandMeasurementKeys) {
    int n = 0;
    double abs_sum = 0, sum = 0;
    for (const FittedHand& h : hands) {
      if (const auto e = ErrorPct(h, key)) ++n, abs_sum += std::abs(*e), sum += *e;
    }
    if (n > 0)
      j[key] = {{"hands", n}, {"mean_abs_error_pct", abs_sum / n}, {"mean_error_pct", sum / n}};
  }
  return j;
}

std::string FittedModelsMarkdown(const MethodRun& method) {
  std::ostringstream out;
  auto row = [&](const std::string& sequence, const std::string& side,
                 const nlohmann::json& hand_info) {
    if (!hand_info.contains("user_model")) return;
    if (out.tellp() == 0)
      out << "| sequence | hand | hand length (mm) | palm length (mm) | palm width (mm) | finger "
             "thickness (mm) |\n|---|---|---:|---:|---:|---:|\n";
    out << fmt::format("| {} | {} |", sequence, side.empty() ? "–" : side);
    for (const char* key : kHandMeasurementKeys) {
      const nlohmann::json& m = hand_info["user_model"];
      out << (m.contains(key) && m[key].is_number() ? fmt::format(" {:.0f} |", m[key].get<double>())
                                                    : std::string(" – |"));
    }
    out << "\n";
  };
  ForEachHandInfo(method, row);
  return out.str();
}

std::string UserModelMarkdown(const EvalRun& run) {
  std::ostringstream out;
  bool any = false;
  for (const MethodRun& m : run.methods) {
    const std::vector<FittedHand> hands = FittedHands(run, m);
    if (hands.empty()) continue;
    if (!any) {
      out << "## User model against the subject\n\n"
             "The subjects' own measurements (synth_info.json), which the tracker never "
             "sees, against the user-specific model it fitted to the depth, measured the same "
             "way (tracker/hand_measurements.h): each cell subject / model (model's error). "
             "The model's finger thickness is two of its Gaussians' sigma, which its "
             "silhouette and E_sim see; the subject's is its surface's.\n\n"
             "| method | sequence | hand | subject | hand length (mm) | palm length (mm) | "
             "palm width (mm) | finger thickness (mm) |\n|---|---|---|---|---:|---:|---:|---:|\n";
      any = true;
    }
    for (const FittedHand& h : hands) {
      out << fmt::format("| {} | {} | {} | {} |", m.name, h.sequence, h.side.empty() ? "–" : h.side,
                         h.subject);
      for (const char* key : kHandMeasurementKeys) {
        const auto e = ErrorPct(h, key);
        out << (e ? fmt::format(" {:.0f} / {:.0f} ({:+.1f}%) |", (*h.truth)[key].get<double>(),
                                (*h.model)[key].get<double>(), *e)
                  : std::string(" – |"));
      }
      out << "\n";
    }
    const nlohmann::json errors = UserModelErrorJson(run, m);
    out << fmt::format("| **{}**: mean absolute error (mean signed) | | | |", m.name);
    for (const char* key : kHandMeasurementKeys) {
      out << (errors.contains(key) ? fmt::format(" **{:.1f}%** ({:+.1f}%) |",
                                                 errors[key]["mean_abs_error_pct"].get<double>(),
                                                 errors[key]["mean_error_pct"].get<double>())
                                   : std::string(" – |"));
    }
    out << "\n";
  }
  if (any) out << "\n";
  return out.str();
}

}  // namespace handtrack::eval
