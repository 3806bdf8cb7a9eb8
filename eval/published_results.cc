#include "eval/published_results.h"

#include <fmt/format.h>

#include <fstream>
#include <set>
#include <stdexcept>

#include "eval/metrics.h"

namespace handtrack::eval {
namespace {

using nlohmann::json;

// A number of a JSON object at `key`, or null.
json NumberAt(const json& j, const std::string& key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key] : json();
}

json PctBelow(const json& j) {
  json pct = json::object();
  for (int t : kErrorThresholdsMm) {
    const std::string key = std::to_string(t);
    pct[key] =
        j.is_object() && j.contains("pct_below_mm") ? NumberAt(j["pct_below_mm"], key) : json();
  }
  return pct;
}

// One source's per-sequence figures from a summary.json-like "sequences" object, where the
// frames scored are the valid frames.
json ScoredSequences(const json& sequences) {
  json out = json::object();
  if (!sequences.is_object()) return out;
  for (const auto& [name, s] : sequences.items()) {
    out[name] = {{"frames", NumberAt(s, "valid_frames")},
                 {"mean_error_mm", NumberAt(s, "mean_error_mm")},
                 {"pct_below_mm", PctBelow(s)}};
  }
  return out;
}

std::string Mm(const json& v, const char* missing = "–") {
  return v.is_number() ? fmt::format("{:.2f}", v.get<double>()) : missing;
}
std::string Pct(const json& v) {
  return v.is_number() ? fmt::format("{:.1f}%", v.get<double>()) : "–";
}
std::string Count(const json& v) {
  return v.is_number() ? fmt::format("{}", v.get<long long>()) : "";
}

}  // namespace

json ReadReferenceJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return json::object();
  json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object())
    throw std::runtime_error(fmt::format("{}: not a JSON object", file.string()));
  return j;
}

void ReadPublishedReferences(const std::filesystem::path& source_dir, EvalRun& run) {
  if (source_dir.empty()) return;  // never relative to the working directory
  run.paper = ReadReferenceJson(source_dir / kPaperReferenceFile);
  run.htrack = ReadReferenceJson(source_dir / kHtrackReferenceFile);
}

json PublishedResultsJson(const EvalRun& run) {
  json sources = json::array();
  const json& paper = run.paper;
  if (!paper.empty()) {
    json seqs = json::object();
    if (paper.contains("sequences") && paper["sequences"].is_object()) {
      for (const auto& [name, s] : paper["sequences"].items()) {
        seqs[name] = {{"frames", NumberAt(s, "frames")},
                      {"mean_error_mm", NumberAt(s, "mean_error_mm")},
                      {"pct_below_mm", PctBelow(s)}};
      }
    }
    sources.push_back({{"source", "Sridhar et al. 2014 (the paper)"},
                       {"data", "real Dexter 1"},
                       {"from", kPaperReferenceFile},
                       {"scored_here", false},
                       {"sequences", seqs},
                       {"overall", {{"mean_error_mm", NumberAt(paper, "overall_mean_error_mm")}}},
                       {"note", paper.value("per_sequence_mean_error", "")}});
    if (paper.contains("multiview_2013")) {
      sources.push_back(
          {{"source", "Sridhar et al. 2013 (multi-view, RGB and depth)"},
           {"data", "real Dexter 1"},
           {"from", kPaperReferenceFile},
           {"scored_here", false},
           {"sequences", json::object()},
           {"overall",
            {{"mean_error_mm", NumberAt(paper["multiview_2013"], "overall_mean_error_mm")}}},
           {"note", "only the overall mean is published"}});
    }
  }
  const json& htrack = run.htrack;
  if (!htrack.empty()) {
    sources.push_back(
        {{"source", "htrack (Tagliasacchi et al., SGP 2015), scored here"},
         {"data", "real Dexter 1"},
         {"from", kHtrackReferenceFile},
         {"scored_here", true},
         {"git", htrack.value("git", "")},
         {"labels", htrack.value("dataset", "")},
         {"sequences", ScoredSequences(htrack.value("sequences", json::object()))},
         {"overall",
          {{"mean_error_mm",
            htrack.contains("overall") ? NumberAt(htrack["overall"], "mean_error_mm") : json()}}},
         {"note",
          "its authors' published outputs (datasets/htrack_dexter1/) scored by handtrack score "
          "against the vendored labels"}});
  }
  if (!run.methods.empty()) {
    const MethodRun& m = run.methods.front();
    json seqs = json::object();
    for (const SequenceRun& s : m.sequences) {
      json pct = json::object();
      for (size_t k = 0; k < kErrorThresholdsMm.size(); ++k)
        pct[std::to_string(kErrorThresholdsMm[k])] = s.score.pct_below[k];
      seqs[s.name] = {{"frames", s.score.valid_frames},
                      {"mean_error_mm", s.score.mean_error_mm},
                      {"pct_below_mm", pct}};
    }
    sources.push_back({{"source", fmt::format("{} (this run)", m.name)},
                       {"data", run.dataset},
                       {"scored_here", true},
                       {"sequences", seqs},
                       {"overall", {{"mean_error_mm", m.overall.mean_error_mm}}}});
  }
  json out = {{"sources", sources}};
  if (htrack.empty())
    out["missing"] =
        fmt::format("{} not found: make htrack-dexter1 writes it", kHtrackReferenceFile);
  return out;
}

std::string PublishedResultsMarkdown(const EvalRun& run) {
  const json table = PublishedResultsJson(run);
  const json& sources = table["sources"];
  std::set<std::string> names;
  for (const json& src : sources)
    for (const auto& [name, s] : src["sequences"].items()) names.insert(name);

  std::string md = "## Published results on the real Dexter 1\n\n";
  md +=
      "| sequence | source | data | frames scored | mean error (mm) | <15 mm | <20 mm | <25 mm "
      "| <30 mm |\n|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const std::string& name : names) {
    bool first = true;
    for (const json& src : sources) {
      if (!src["sequences"].contains(name)) continue;
      const json& s = src["sequences"][name];
      const json& pct = s["pct_below_mm"];
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", first ? name : "",
                        src["source"].get<std::string>(), src["data"].get<std::string>(),
                        Count(s["frames"]), Mm(s["mean_error_mm"], "not given"), Pct(pct["15"]),
                        Pct(pct["20"]), Pct(pct["25"]), Pct(pct["30"]));
      first = false;
    }
  }
  bool first = true;
  for (const json& src : sources) {
    long long frames = 0;
    for (const auto& [name, s] : src["sequences"].items())
      if (s["frames"].is_number()) frames += s["frames"].get<long long>();
    md += fmt::format("| {} | {} | {} | {} | **{}** | | | | |\n",
                      first ? "**overall** (mean of sequences)" : "",
                      src["source"].get<std::string>(), src["data"].get<std::string>(),
                      src["scored_here"].get<bool>() ? Count(json(frames)) : "",
                      Mm(src["overall"]["mean_error_mm"]));
    first = false;
  }
  md += "\n";
  for (const json& src : sources) {
    if (!src.contains("from")) continue;  // this run: described above the table
    const std::string note = src.value("note", "");
    std::string line =
        fmt::format("- {} (`{}`", src["source"].get<std::string>(), src["from"].get<std::string>());
    if (src.contains("git") && !src["git"].get<std::string>().empty())
      line += fmt::format(", code `{}`", src["git"].get<std::string>());
    line += ")";
    if (!note.empty()) line += ": " + note;
    md += line + ".\n";
  }
  if (run.paper.contains("frames_note"))
    md += fmt::format("- The paper's frames: {}\n", run.paper["frames_note"].get<std::string>());
  if (table.contains("missing"))
    md += fmt::format("- htrack: not shown, {}.\n", table["missing"].get<std::string>());
  // The synthetic sets say what they are (synth_info.json); other data is named only.
  const bool synthetic = run.dataset_info.contains("role");
  md += fmt::format(
      "- Frames scored: frames with a prediction and at least one valid fingertip label. The "
      "published figures are on the real Dexter 1; this run's on `{}`{}.\n\n",
      run.dataset,
      synthetic ? ", a synthetic set, not the real Dexter 1: the rows stand side by side, the "
                  "data differ"
                : "");
  return md;
}

}  // namespace handtrack::eval
