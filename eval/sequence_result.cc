#include "eval/sequence_result.h"

#include <fmt/format.h>

#include "datasets/file_io.h"

namespace handtrack::eval {
namespace {

using nlohmann::json;

constexpr int kFormat = 1;  // raised when the file's layout changes

json Optional(const std::optional<double>& x) { return x ? json(*x) : json(); }

std::optional<double> OptionalOf(const json& j) {
  if (j.is_null()) return std::nullopt;
  return j.get<double>();
}

json ReadOptionsJson(const datasets::SequenceOptions& read) {
  return {
      {"max_frames", read.max_frames},
      {"label_axes", read.label_axes ? json(datasets::LabelAxesName(*read.label_axes)) : json()}};
}

json SequenceInfoJson(const SequenceInfo& s) {
  const datasets::AxisCheck& a = s.axis_check;
  return {{"name", s.name},
          {"label_frames", s.label_frames},
          {"warnings", s.warnings},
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
  json tips = json::array();
  for (const Eigen::Vector3d& t : m.tips_in_camera) tips.insert(tips.end(), {t.x(), t.y(), t.z()});
  json j = {{"tips_mm", tips},
            {"preprocess_ms", m.preprocess_ms},
            {"optimize_ms", m.optimize_ms},
            {"lost", m.lost},
            {"recovery_tried", m.recovery_tried},
            {"reinitialised", m.reinitialised},
            {"silhouette_iou", Optional(m.silhouette_iou)}};
  if (m.model) {
    const UserScales& s = m.model->scales;
    j["model"] = {{"scales", {s.length, s.width, s.depth, s.sigma}},
                  {"theta", std::vector<double>(m.model->theta.data(),
                                                m.model->theta.data() + kNumPoseParams)}};
  }
  if (!run.errors_mm.empty()) {
    j["error_mm"] = Optional(run.errors_mm[f]);
    json tip_errors = json::array();
    for (const auto& e : run.tip_errors_mm[f]) tip_errors.push_back(Optional(e));
    j["tip_errors_mm"] = tip_errors;
  }
  return j;
}

void AddFrame(const json& j, SequenceRun& run) {
  MethodFrame m;
  const auto tips = j.at("tips_mm").get<std::array<double, 15>>();
  for (int k = 0; k < 5; ++k) m.tips_in_camera[k] = {tips[3 * k], tips[3 * k + 1], tips[3 * k + 2]};
  m.preprocess_ms = j.at("preprocess_ms").get<double>();
  m.optimize_ms = j.at("optimize_ms").get<double>();
  m.lost = j.at("lost").get<bool>();
  m.recovery_tried = j.at("recovery_tried").get<bool>();
  m.reinitialised = j.at("reinitialised").get<bool>();
  m.silhouette_iou = OptionalOf(j.at("silhouette_iou"));
  if (j.contains("model")) {
    const auto s = j["model"].at("scales").get<std::array<double, 4>>();
    const auto theta = j["model"].at("theta").get<std::array<double, kNumPoseParams>>();
    m.model = ModelPose{Eigen::Map<const HandPose>(theta.data()), {s[0], s[1], s[2], s[3]}};
  }
  run.frames.push_back(m);
  if (!j.contains("error_mm")) return;
  run.errors_mm.push_back(OptionalOf(j["error_mm"]));
  const json& tip_errors = j.at("tip_errors_mm");
  std::array<std::optional<double>, 5> e;
  for (int k = 0; k < 5; ++k) e[k] = OptionalOf(tip_errors.at(k));
  run.tip_errors_mm.push_back(e);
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
    for (const json& frame : j.at("frames")) AddFrame(frame, done.run);
    if (!done.run.errors_mm.empty()) {
      if (done.run.errors_mm.size() != done.run.frames.size())
        throw std::invalid_argument("some frames have errors, others not");
      ScoreFromErrors(done.run);
    }
    saved.run = std::move(done);
  } catch (const std::exception& e) {  // not JSON, or not the layout written above
    saved.mismatch = fmt::format("not a sequence result: {}", e.what());
  }
  return saved;
}

}  // namespace handtrack::eval
