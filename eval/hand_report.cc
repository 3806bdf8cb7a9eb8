#include "eval/hand_report.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <sstream>

#include "eval/hand_scores.h"
#include "eval/report.h"

namespace handtrack::eval {
namespace {

nlohmann::json PartJson(int frames, double mean_error_mm) {
  return {{"frames", frames}, {"mean_error_mm", mean_error_mm}};
}

nlohmann::json RatioJson(const std::optional<double>& ratio) {
  return ratio ? nlohmann::json(*ratio) : nlohmann::json();
}

std::optional<double> Ratio(const HandRun& h) {
  if (h.overlap.valid_frames == 0 || h.apart.valid_frames == 0 || h.apart.mean_error_mm <= 0)
    return std::nullopt;
  return h.overlap.mean_error_mm / h.apart.mean_error_mm;
}

std::string RatioCell(const std::optional<double>& ratio) {
  return ratio ? fmt::format("{:.2f}", *ratio) : "–";
}

// A mean over frames, or "–" without any.
std::string MeanCell(int frames, double mean_error_mm) {
  return frames > 0 ? fmt::format("{:.2f}", mean_error_mm) : "–";
}

// Frames in which a method gave its own hand as each side (right, left), over a run.
std::array<int, 2> OwnSideFrames(const MethodRun& m) {
  std::array<int, 2> n{};
  for (const SequenceRun& s : m.sequences) {
    for (const MethodFrame& f : s.frames) {
      if (f.side) ++n[*f.side == HandSide::kLeft];
    }
  }
  return n;
}

bool TracksTwoHands(const MethodRun& m) {
  for (const SequenceRun& s : m.sequences) {
    for (const MethodFrame& f : s.frames) {
      if (f.second_hand) return true;
    }
  }
  return false;
}

bool SaysSide(const MethodRun& m) {
  const std::array<int, 2> n = OwnSideFrames(m);
  return n[0] + n[1] > 0;
}

// Per hand, its failed frames by how they failed (failure_kinds.h), each cell the apart
// frames' count / the overlap frames'.
std::string HandFailureKindsMarkdown(const EvalRun& run, const MethodRun& m) {
  std::string out =
      "How each hand's failed frames (over 25 mm) failed (`eval/failure_kinds.h`, as in "
      "\"How the failed frames failed\" above), each cell the apart frames / the overlap "
      "frames:\n\n| hand | failed | mirrored | misnamed | displaced | other |\n"
      "|---|---:|---:|---:|---:|---:|\n";
  for (const HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    std::array<std::array<int, 2>, kNumFailureKinds> n{};  // [kind][overlap]
    for (size_t i = 0; i < m.sequences.size(); ++i) {
      const std::vector<int>& overlap =
          i < run.sequences.size() ? run.sequences[i].hands_overlap_px : std::vector<int>{};
      for (const HandRun& h : m.sequences[i].hands) {
        if (h.side != side) continue;
        for (size_t f = 0; f < h.failure_kinds.size(); ++f)
          ++n[static_cast<int>(h.failure_kinds[f])][f < overlap.size() && overlap[f] > 0];
      }
    }
    std::array<int, 2> failed{};
    for (const FailureKind k : kFailedKinds)
      failed[0] += n[static_cast<int>(k)][0], failed[1] += n[static_cast<int>(k)][1];
    out += fmt::format("| {} | {} / {} |", HandSideName(side), failed[0], failed[1]);
    for (const FailureKind k : kFailedKinds)
      out += fmt::format(" {} / {} |", n[static_cast<int>(k)][0], n[static_cast<int>(k)][1]);
    out += "\n";
  }
  return out + "\n";
}

}  // namespace

bool HasTwoHandSequences(const EvalRun& run) {
  for (const SequenceInfo& s : run.sequences) {
    if (s.two_hands()) return true;
  }
  return false;
}

nlohmann::json SequenceHandsJson(const SequenceRun& run) {
  if (run.hands.empty()) return nullptr;
  nlohmann::json hands = nlohmann::json::object();
  for (const HandRun& h : run.hands) {
    hands[std::string(HandSideName(h.side))] = {
        {"reported_frames", h.reported_frames},
        {"valid_frames", h.score.valid_frames},
        {"mean_error_mm", h.score.mean_error_mm},
        {"pct_below_mm", PctBelowJson(h.score)},
        {"overlap", PartJson(h.overlap.valid_frames, h.overlap.mean_error_mm)},
        {"apart", PartJson(h.apart.valid_frames, h.apart.mean_error_mm)},
        {"overlap_ratio", RatioJson(Ratio(h))}};
    nlohmann::json kinds = nlohmann::json::object();
    for (const FailureKind k : kFailedKinds) {
      kinds[std::string(FailureKindName(k))] =
          static_cast<int>(std::count(h.failure_kinds.begin(), h.failure_kinds.end(), k));
    }
    hands[std::string(HandSideName(h.side))]["failed_kinds"] = kinds;
  }
  return hands;
}

nlohmann::json OverallHandsJson(const MethodRun& method) {
  const std::vector<HandOverall> overall = HandOveralls(method);
  if (overall.empty()) return nullptr;
  nlohmann::json hands = nlohmann::json::object();
  for (const HandOverall& o : overall) {
    hands[std::string(HandSideName(o.side))] = {
        {"sequences", o.sequences},
        {"mean_error_mm", o.mean_error_mm},
        {"overlap", PartJson(o.overlap_frames, o.overlap_mean_mm)},
        {"apart", PartJson(o.apart_frames, o.apart_mean_mm)},
        {"overlap_ratio", RatioJson(o.overlap_ratio())}};
  }
  return hands;
}

std::string TwoHandsMarkdown(const EvalRun& run) {
  if (!HasTwoHandSequences(run)) return "";
  std::ostringstream out;
  out << "## Two hands\n\n"
         "Each hand a method gives is scored against the labels of its side. Overlap: the "
         "frames where the two hands meet in the image (`hands_overlap_px` > 0 in "
         "annotations/hands_overlap.txt); apart: the others. The ratio is the overlap "
         "frames' mean error over the apart frames'. A single-hand method gives one hand a "
         "frame, scored against the labels of its side; the other hand of that frame is "
         "unscored.\n\n";
  for (const MethodRun& m : run.methods) {
    out << fmt::format("### {}\n\n", m.name);
    if (!TracksTwoHands(m)) {
      const std::array<int, 2> n = OwnSideFrames(m);
      out << (SaysSide(m)
                  ? fmt::format(
                        "Single-hand method: its hand was a right hand in {} frames and a left "
                        "hand in {}; the other hand of each frame is unscored.\n\n",
                        n[0], n[1])
                  : std::string("Single-hand method that does not say which hand: scored as a "
                                "right hand; the left hand is unscored.\n\n"));
    }
    out << "| sequence | hand | scored | mean error (mm) | <15 mm | <20 mm | <25 mm | <30 mm | "
           "overlap frames | overlap (mm) | apart (mm) | overlap / apart |\n"
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const SequenceRun& s : m.sequences) {
      for (const HandRun& h : s.hands) {
        const std::string_view side = HandSideName(h.side);
        if (h.reported_frames == 0) {
          out << fmt::format("| {} | {} | 0 | unscored (not tracked) | | | | | | | | |\n", s.name,
                             side);
          continue;
        }
        const SequenceScore& c = h.score;
        out << fmt::format(
            "| {} | {} | {} | {:.2f} | {:.1f}% | {:.1f}% | {:.1f}% | {:.1f}% | {} | {} | {} | {} "
            "|\n",
            s.name, side, c.valid_frames, c.mean_error_mm, c.pct_below[0], c.pct_below[1],
            c.pct_below[2], c.pct_below[3], h.overlap.valid_frames,
            MeanCell(h.overlap.valid_frames, h.overlap.mean_error_mm),
            MeanCell(h.apart.valid_frames, h.apart.mean_error_mm), RatioCell(Ratio(h)));
      }
    }
    for (const HandOverall& o : HandOveralls(m)) {
      if (o.sequences == 0) {
        out << fmt::format("| **overall** | {} | | unscored (not tracked) | | | | | | | | |\n",
                           HandSideName(o.side));
        continue;
      }
      out << fmt::format("| **overall** | {} | | **{:.2f}** | | | | | {} | {} | {} | {} |\n",
                         HandSideName(o.side), o.mean_error_mm, o.overlap_frames,
                         MeanCell(o.overlap_frames, o.overlap_mean_mm),
                         MeanCell(o.apart_frames, o.apart_mean_mm), RatioCell(o.overlap_ratio()));
    }
    out << "\nOverall: the mean error is the mean of the sequences' means; overlap and apart "
           "are over all their frames.\n\n";
    if (TracksTwoHands(m)) {
      std::vector<std::string> cells;
      int swapped = 0, frames = 0;
      for (const SequenceRun& s : m.sequences) {
        if (s.hands.size() != 2) continue;
        const int n = SwappedFrames(s);
        cells.push_back(fmt::format("{} {}", s.name, n));
        swapped += n, frames += static_cast<int>(s.frames.size());
      }
      out << fmt::format(
          "Swapped hands (frames where each hand is nearer the other hand's labels than its "
          "own): {}; {} of {} frames.\n\n",
          fmt::join(cells, ", "), swapped, frames);
      out << HandFailureKindsMarkdown(run, m);
    }
  }
  return out.str();
}

std::string HandSideMarkdown(const EvalRun& run) {
  std::ostringstream rows;
  for (const MethodRun& m : run.methods) {
    if (!SaysSide(m)) continue;
    for (size_t i = 0; i < run.sequences.size() && i < m.sequences.size(); ++i) {
      const SequenceInfo& info = run.sequences[i];
      if (info.labelled_sides.size() != 1) continue;
      const SequenceRun& s = m.sequences[i];
      const std::optional<HandSide> tracked = TrackedSide(s);
      std::string sim = "–", iou = "–";
      if (s.info.contains("side_decision")) {
        const nlohmann::json& d = s.info["side_decision"];
        sim = fmt::format("{:.1f} / {:.1f}", d["sim_sum"].value("right", 0.0),
                          d["sim_sum"].value("left", 0.0));
        iou = fmt::format("{:.2f} / {:.2f}", d["iou_sum"].value("right", 0.0),
                          d["iou_sum"].value("left", 0.0));
      }
      rows << fmt::format(
          "| {} | {} | {} | {}{} | {} | {} |\n", m.name, s.name,
          HandSideName(info.labelled_sides[0]), tracked ? HandSideName(*tracked) : "–",
          tracked && *tracked != info.labelled_sides[0] ? " **(differs)**" : "", sim, iou);
    }
  }
  if (rows.str().empty()) return "";
  std::string md =
      "## Hand side\n\nPer method that says which hand it tracked: the side each sequence is "
      "labelled (its annotations folder) and the side the method tracked it as (its last "
      "frame's). For `hands.side = auto`, the sums the choice compared over its first "
      "frames with a hand (`side_decision`): E_sim and silhouette IoU of the right and the "
      "left model.\n\n| method | sequence | labelled | tracked | E_sim sum (right / left) | "
      "IoU sum (right / left) |\n|---|---|---|---|---:|---:|\n" +
      rows.str() + "\n";
  for (const std::string& w : SideWarnings(run.sequences, run.methods))
    md += fmt::format("**Warning**: {}.\n\n", w);
  return md;
}

std::string MethodSummaryLine(const MethodRun& method) {
  std::string line = fmt::format(
      "{}: mean fingertip error {:.2f} mm over {} sequences ({:.2f} mm over all frames)",
      method.name, method.overall.mean_error_mm, method.sequences.size(),
      method.overall.mean_error_mm_all_frames);
  // Of a method that gives two hands a frame; a single-hand method's own hand is the line's.
  const std::vector<HandOverall> hands =
      TracksTwoHands(method) ? HandOveralls(method) : std::vector<HandOverall>{};
  if (hands.empty()) return line;
  std::vector<std::string> parts;
  for (const HandOverall& h : hands)
    parts.push_back(h.sequences > 0
                        ? fmt::format("{} {:.2f} mm", HandSideName(h.side), h.mean_error_mm)
                        : fmt::format("{} unscored", HandSideName(h.side)));
  return line + fmt::format(
                    "; of the two-hand sequences each hand: {} (the figures before: "
                    "each frame's own hand, of two the right)",
                    fmt::join(parts, ", "));
}

}  // namespace handtrack::eval
