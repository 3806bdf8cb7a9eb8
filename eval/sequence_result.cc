#include "eval/sequence_result.h"

#include <fmt/format.h>

#include <stdexcept>

#include "datasets/file_io.h"
#include "eval/hand_scores.h"

namespace handtrack::eval {
namespace {

using nlohmann::json;

// Raised when the file's layout changes. 2: hand sides, a second hand, per-hand errors.
constexpr int kFormat = 2;

json Optional(const std::optional<double>& x) { return x ? json(*x) : json(); }

std::optional<double> OptionalOf(const json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

HandSide SideOf(const json& j) {
  const auto side = ParseHandSide(j.get<std::string>());
  if (!side) throw std::invalid_argument("not a hand side: " + j.dump());
  return *side;
}

json TipsJson(const Fingertips& tips_in_camera) {
  json tips = json::array();
  for (const Eigen::Vector3d& t : tips_in_camera) tips.insert(tips.end(), {t.x(), t.y(), t.z()});
  return tips;
}

Fingertips TipsOf(const json& j) {
  const auto tips = j.get<std::array<double, 15>>();
  Fingertips out;
  for (int k = 0; k < 5; ++k) out[k] = {tips[3 * k], tips[3 * k + 1], tips[3 * k + 2]};
  return out;
}

json ModelJson(const ModelPose& model) {
  const UserScales& s = model.scales;
  return {{"scales", {s.length, s.width, s.depth, s.sigma, s.fingers}},
          {"side", HandSideName(s.side)},
          {"theta", std::vector<double>(model.theta.data(), model.theta.data() + kNumPoseParams)}};
}

ModelPose ModelOf(const json& j) {
  // Length, width, depth, sigma and fingers (absent from the files of before it: 1).
  const auto s = j.at("scales").get<std::vector<double>>();
  if (s.size() != 4 && s.size() != 5)
    throw std::runtime_error(fmt::format("a model's scales are {} numbers, not 5", s.size()));
  const auto theta = j.at("theta").get<std::array<double, kNumPoseParams>>();
  ModelPose model{Eigen::Map<const HandPose>(theta.data()),
                  {s[0], s[1], s[2], s[3], s.size() > 4 ? s[4] : 1.0}};
  model.scales.side = SideOf(j.at("side"));
  return model;
}

json ReadOptionsJson(const datasets::SequenceOptions& read) {
  return {
      {"max_frames", read.max_frames},
      {"label_axes", read.label_axes ? json(datasets::LabelAxesName(*read.label_axes)) : json()}};
}

json SequenceInfoJson(const SequenceInfo& s) {
  const datasets::AxisCheck& a = s.axis_check;
  json sides = json::array();
  for (HandSide side : s.labelled_sides) sides.push_back(HandSideName(side));
  return {{"name", s.name},
          {"label_frames", s.label_frames},
          {"warnings", s.warnings},
          {"labelled_sides", sides},
          {"hands_overlap_px", s.hands_overlap_px},
          {"axis_check",
           {{"chosen", datasets::LabelAxesName(a.chosen)},
            {"agree_fraction", a.agree_fraction},
            {"points_tested", a.points_tested},
            {"agrees", a.agrees},
            {"overridden", a.overridden},
            {"without_depth", a.without_depth}}}};
}

SequenceInfo SequenceInfoOf(const json& j) {
  SequenceInfo s;
  s.name = j.at("name").get<std::string>();
  s.label_frames = j.at("label_frames").get<int>();
  s.warnings = j.at("warnings").get<std::vector<std::string>>();
  for (const json& side : j.at("labelled_sides")) s.labelled_sides.push_back(SideOf(side));
  s.hands_overlap_px = j.at("hands_overlap_px").get<std::vector<int>>();
  const json& a = j.at("axis_check");
  const auto chosen = datasets::ParseLabelAxes(a.at("chosen").get<std::string>());
  if (!chosen) throw std::invalid_argument("axis_check.chosen is not a label axes name");
  s.axis_check.chosen = *chosen;
  s.axis_check.agree_fraction = a.at("agree_fraction").get<std::array<double, 4>>();
  s.axis_check.points_tested = a.at("points_tested").get<int>();
  s.axis_check.agrees = a.at("agrees").get<bool>();
  s.axis_check.overridden = a.at("overridden").get<bool>();
  s.axis_check.without_depth = a.at("without_depth").get<bool>();
  return s;
}

// One frame: what the method gave and, when scored, its errors.
json FrameJson(const SequenceRun& run, size_t f) {
  const MethodFrame& m = run.frames[f];
  json j = {{"tips_mm", TipsJson(m.tips_in_camera)},
            {"preprocess_ms", m.preprocess_ms},
            {"optimize_ms", m.optimize_ms},
            {"lost", m.lost},
            {"recovery_tried", m.recovery_tried},
            {"reinitialised", m.reinitialised},
            {"silhouette_iou", Optional(m.silhouette_iou)}};
  if (m.iterations) j["iterations"] = *m.iterations;
  if (!m.alarms.empty()) j["alarms"] = m.alarms;
  if (m.model) j["model"] = ModelJson(*m.model);
  if (m.side) j["side"] = HandSideName(*m.side);
  if (m.second_hand) {
    const SecondHand& h = *m.second_hand;
    j["second_hand"] = {{"tips_mm", TipsJson(h.tips_in_camera)},
                        {"lost", h.lost},
                        {"silhouette_iou", Optional(h.silhouette_iou)}};
    if (h.model) j["second_hand"]["model"] = ModelJson(*h.model);
  }
  if (!run.hands.empty()) {
    json hands = json::array();
    for (const HandRun& h : run.hands) hands.push_back(Optional(h.errors_mm[f]));
    j["hand_errors_mm"] = hands;  // per run.hands, right before left
    json others = json::array();
    for (const HandRun& h : run.hands)
      if (f < h.other_side_errors_mm.size()) others.push_back(Optional(h.other_side_errors_mm[f]));
    if (others.size() == run.hands.size()) j["hand_other_side_errors_mm"] = others;
    json kinds = json::array();
    for (const HandRun& h : run.hands)
      if (f < h.failure_kinds.size()) kinds.push_back(FailureKindName(h.failure_kinds[f]));
    if (kinds.size() == run.hands.size()) j["hand_failure_kinds"] = kinds;
  }
  if (!run.errors_mm.empty()) {
    j["error_mm"] = Optional(run.errors_mm[f]);
    json tip_errors = json::array();
    for (const auto& e : run.tip_errors_mm[f]) tip_errors.push_back(Optional(e));
    j["tip_errors_mm"] = tip_errors;
    if (f < run.failure_kinds.size() && run.failure_kinds[f] != FailureKind::kNone)
      j["failure_kind"] = FailureKindName(run.failure_kinds[f]);
  }
  return j;
}

FailureKind KindOf(const json& j) {
  const std::string name = j.get<std::string>();
  const std::optional<FailureKind> kind = FailureKindOf(name);
  if (!kind) throw std::runtime_error(fmt::format("unknown failure kind '{}'", name));
  return *kind;
}

void AddFrame(const json& j, SequenceRun& run) {
  MethodFrame m;
  m.tips_in_camera = TipsOf(j.at("tips_mm"));
  m.preprocess_ms = j.at("preprocess_ms").get<double>();
  m.optimize_ms = j.at("optimize_ms").get<double>();
  m.lost = j.at("lost").get<bool>();
  m.recovery_tried = j.at("recovery_tried").get<bool>();
  m.reinitialised = j.at("reinitialised").get<bool>();
  m.silhouette_iou = OptionalOf(j.at("silhouette_iou"));
  if (j.contains("iterations")) m.iterations = j["iterations"].get<int>();
  if (j.contains("alarms")) m.alarms = j["alarms"].get<std::string>();
  if (j.contains("model")) m.model = ModelOf(j["model"]);
  if (j.contains("side")) m.side = SideOf(j["side"]);
  if (j.contains("second_hand")) {
    const json& h = j["second_hand"];
    SecondHand second{TipsOf(h.at("tips_mm")), std::nullopt, h.at("lost").get<bool>(),
                      OptionalOf(h.at("silhouette_iou"))};
    if (h.contains("model")) second.model = ModelOf(h["model"]);
    m.second_hand = second;
  }
  run.frames.push_back(m);
  if (j.contains("hand_errors_mm")) {
    const json& errors = j["hand_errors_mm"];
    for (size_t h = 0; h < run.hands.size() && h < errors.size(); ++h) {
      run.hands[h].errors_mm.push_back(OptionalOf(errors[h]));
      run.hands[h].reported_frames += HandTips(m, run.hands[h].side) != nullptr;
    }
    if (j.contains("hand_other_side_errors_mm")) {
      const json& others = j["hand_other_side_errors_mm"];
      for (size_t h = 0; h < run.hands.size() && h < others.size(); ++h)
        run.hands[h].other_side_errors_mm.push_back(OptionalOf(others[h]));
    }
    if (j.contains("hand_failure_kinds")) {
      const json& kinds = j["hand_failure_kinds"];
      for (size_t h = 0; h < run.hands.size() && h < kinds.size(); ++h)
        run.hands[h].failure_kinds.push_back(KindOf(kinds[h]));
    }
  }
  if (!j.contains("error_mm")) return;
  run.errors_mm.push_back(OptionalOf(j["error_mm"]));
  const json& tip_errors = j.at("tip_errors_mm");
  std::array<std::optional<double>, 5> e;
  for (int k = 0; k < 5; ++k) e[k] = OptionalOf(tip_errors.at(k));
  run.tip_errors_mm.push_back(e);
  run.failure_kinds.push_back(j.contains("failure_kind") ? KindOf(j["failure_kind"])
                                                         : FailureKind::kNone);
}

// What differs between the file's origin and this run's; empty when nothing that matters.
std::string OriginMismatch(const json& j, const ResultOrigin& origin) {
  if (j.at("format").get<int>() != kFormat)
    return fmt::format("written in format {}, this program's is {}", j["format"].dump(), kFormat);
  const std::string hash = j.at("dataset_hash").get<std::string>();
  if (hash != origin.dataset_hash)
    return fmt::format("made from other data (dataset hash {}, this run's {})", hash,
                       origin.dataset_hash);
  const std::string program = j.at("program").get<std::string>();
  if (program != origin.program)
    return fmt::format("made by another build of the program ({}, this one {})", program,
                       origin.program);
  const json read = ReadOptionsJson(origin.read);
  if (j.at("read") != read)
    return fmt::format("made with other frame options ({}, this run {})", j["read"].dump(),
                       read.dump());
  if (j.at("config") != origin.config) {
    const json patch = json::diff(j["config"], origin.config);
    const json::json_pointer key(patch.at(0).at("path").get<std::string>());
    const json& config = j["config"];
    return fmt::format("made with another config ({}: {} there, {} here)", key.to_string(),
                       config.contains(key) ? config[key].dump() : "none",
                       origin.config.contains(key) ? origin.config[key].dump() : "none");
  }
  return "";
}

}  // namespace

std::filesystem::path SequenceResultFile(const std::filesystem::path& config_dir,
                                         const std::string& sequence) {
  return config_dir / "sequences" / (sequence + ".json");
}

void WriteSequenceResult(const std::filesystem::path& file, const ResultOrigin& origin,
                         const SequenceInfo& sequence, const SequenceRun& run) {
  json frames = json::array();
  for (size_t f = 0; f < run.frames.size(); ++f) frames.push_back(FrameJson(run, f));
  const json j = {{"format", kFormat},
                  {"config", origin.config},
                  {"dataset_hash", origin.dataset_hash},
                  {"program", origin.program},
                  {"git", origin.git},
                  {"read", ReadOptionsJson(origin.read)},
                  {"sequence", SequenceInfoJson(sequence)},
                  {"info", run.info},
                  {"frames", frames}};
  datasets::WriteFileAtomically(file, j.dump() + "\n");
}

SavedResult ReadSequenceResult(const std::filesystem::path& file, const ResultOrigin& origin) {
  SavedResult saved;
  try {
    const json j = json::parse(datasets::ReadWholeFile(file));
    saved.mismatch = OriginMismatch(j, origin);
    if (!saved.mismatch.empty()) return saved;
    FinishedRun done;
    done.sequence = SequenceInfoOf(j.at("sequence"));
    if (done.sequence.name != file.stem().string()) {
      saved.mismatch = fmt::format("holds sequence {}", done.sequence.name);
      return saved;
    }
    done.run.name = done.sequence.name;
    done.run.info = j.at("info");
    // A two-hand sequence's runs hold an error per labelled hand (once scored).
    const std::vector<HandSide>& sides = done.sequence.labelled_sides;
    if (sides.size() == 2 && !j.at("frames").empty() && j["frames"][0].contains("hand_errors_mm")) {
      for (HandSide side : sides) done.run.hands.emplace_back().side = side;
    }
    for (const json& frame : j.at("frames")) AddFrame(frame, done.run);
    if (!done.run.errors_mm.empty()) {
      if (done.run.errors_mm.size() != done.run.frames.size())
        throw std::invalid_argument("some frames have errors, others not");
      ScoreFromErrors(done.run);
    }
    for (const HandRun& h : done.run.hands) {
      if (h.errors_mm.size() != done.run.frames.size())
        throw std::invalid_argument("some frames have hand errors, others not");
    }
    if (!done.run.hands.empty()) ScoreHandsFromErrors(done.sequence.hands_overlap_px, done.run);
    saved.run = std::move(done);
  } catch (const std::exception& e) {  // not JSON, or not the layout written above
    saved.mismatch = fmt::format("not a sequence result: {}", e.what());
  }
  return saved;
}

}  // namespace handtrack::eval
