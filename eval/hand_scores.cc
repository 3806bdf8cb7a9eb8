#include "eval/hand_scores.h"

#include <fmt/format.h>

#include <stdexcept>

namespace handtrack::eval {
namespace {

// The errors of the frames that `overlap` (or, when false, the others) selects.
std::vector<std::optional<double>> Selected(const std::vector<std::optional<double>>& errors_mm,
                                            const std::vector<int>& overlap_px, bool overlap) {
  std::vector<std::optional<double>> out(errors_mm.size());
  for (size_t f = 0; f < errors_mm.size(); ++f) {
    const bool overlapping = f < overlap_px.size() && overlap_px[f] > 0;
    if (overlapping == overlap) out[f] = errors_mm[f];
  }
  return out;
}

}  // namespace

const Fingertips* HandTips(const MethodFrame& frame, HandSide side) {
  const HandSide own = frame.side.value_or(HandSide::kRight);
  if (own == side) return &frame.tips_in_camera;
  if (frame.second_hand && OtherSide(own) == side) return &frame.second_hand->tips_in_camera;
  return nullptr;
}

void ScoreHands(const std::vector<datasets::HandLabels>& hands, const std::vector<int>& overlap_px,
                SequenceRun& run) {
  run.hands.clear();
  for (const datasets::HandLabels& labels : hands) {
    if (labels.frames.size() < run.frames.size()) {
      throw std::invalid_argument(fmt::format("sequence {}: {} frames to score but {} {} labels",
                                              run.name, run.frames.size(), labels.frames.size(),
                                              HandSideName(labels.side)));
    }
  }
  for (const datasets::HandLabels& labels : hands) {
    const datasets::HandLabels* other = nullptr;
    for (const datasets::HandLabels& h : hands)
      if (h.side != labels.side) other = &h;
    HandRun hand;
    hand.side = labels.side;
    for (size_t f = 0; f < run.frames.size(); ++f) {
      const Fingertips* tips = HandTips(run.frames[f], labels.side);
      hand.reported_frames += tips != nullptr;
      hand.errors_mm.push_back(tips ? FrameFingertipError(*tips, labels.frames[f]) : std::nullopt);
      hand.failure_kinds.push_back(tips ? ClassifyFailure(*tips, labels.frames[f])
                                        : FailureKind::kNone);
      if (other)
        hand.other_side_errors_mm.push_back(tips ? FrameFingertipError(*tips, other->frames[f])
                                                 : std::nullopt);
    }
    run.hands.push_back(std::move(hand));
  }
  ScoreHandsFromErrors(overlap_px, run);
}

void ScoreHandsFromErrors(const std::vector<int>& overlap_px, SequenceRun& run) {
  std::vector<double> frame_ms;
  for (const MethodFrame& f : run.frames) frame_ms.push_back(f.frame_ms());
  for (HandRun& hand : run.hands) {
    hand.score = ScoreSequence(hand.errors_mm, frame_ms);
    hand.overlap = ScoreSequence(Selected(hand.errors_mm, overlap_px, true), frame_ms);
    hand.apart = ScoreSequence(Selected(hand.errors_mm, overlap_px, false), frame_ms);
  }
}

int SwappedFrames(const SequenceRun& run) {
  if (run.hands.size() != 2) return 0;
  const HandRun &a = run.hands[0], &b = run.hands[1];
  int swapped = 0;
  for (size_t f = 0; f < a.other_side_errors_mm.size() && f < b.other_side_errors_mm.size() &&
                     f < a.errors_mm.size() && f < b.errors_mm.size();
       ++f) {
    const auto nearer_other = [f](const HandRun& h) {
      return h.errors_mm[f] && h.other_side_errors_mm[f] &&
             *h.other_side_errors_mm[f] < *h.errors_mm[f];
    };
    swapped += nearer_other(a) && nearer_other(b);
  }
  return swapped;
}

std::vector<HandOverall> HandOveralls(const MethodRun& method) {
  std::vector<HandOverall> out;
  for (HandSide side : {HandSide::kRight, HandSide::kLeft}) {
    HandOverall o;
    o.side = side;
    bool any = false;
    double sum_means = 0, sum_overlap = 0, sum_apart = 0;
    for (const SequenceRun& s : method.sequences) {
      for (const HandRun& h : s.hands) {
        if (h.side != side) continue;
        any = true;
        if (h.reported_frames == 0 || h.score.valid_frames == 0) continue;
        ++o.sequences, sum_means += h.score.mean_error_mm;
        sum_overlap += h.overlap.mean_error_mm * h.overlap.valid_frames;
        sum_apart += h.apart.mean_error_mm * h.apart.valid_frames;
        o.overlap_frames += h.overlap.valid_frames, o.apart_frames += h.apart.valid_frames;
      }
    }
    if (!any) continue;
    if (o.sequences > 0) o.mean_error_mm = sum_means / o.sequences;
    if (o.overlap_frames > 0) o.overlap_mean_mm = sum_overlap / o.overlap_frames;
    if (o.apart_frames > 0) o.apart_mean_mm = sum_apart / o.apart_frames;
    out.push_back(o);
  }
  return out;
}

std::optional<HandSide> TrackedSide(const SequenceRun& run) {
  if (run.frames.empty()) return std::nullopt;
  return run.frames.back().side;
}

std::vector<std::string> SideWarnings(const std::vector<SequenceInfo>& sequences,
                                      const std::vector<MethodRun>& methods) {
  std::vector<std::string> warnings;
  for (const MethodRun& m : methods) {
    const std::string who = m.name == "tracker" ? "the tracker" : m.name;
    for (size_t s = 0; s < sequences.size() && s < m.sequences.size(); ++s) {
      if (sequences[s].labelled_sides.size() != 1) continue;
      const HandSide labelled = sequences[s].labelled_sides[0];
      const std::optional<HandSide> tracked = TrackedSide(m.sequences[s]);
      if (!tracked || *tracked == labelled) continue;
      warnings.push_back(fmt::format("sequence {} is labelled {}; {} tracked it as {}",
                                     sequences[s].name, HandSideName(labelled), who,
                                     HandSideName(*tracked)));
    }
  }
  return warnings;
}

}  // namespace handtrack::eval
