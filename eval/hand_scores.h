// Hands with sides in the evaluation: a two-hand sequence scored per hand, each hand a
// method gave against the labels of its side, with the frames where the hands overlap in
// the image (hands_overlap_px > 0) apart from the others; and the side a single-hand
// method tracked a sequence as, against the side it is labelled.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "datasets/hand_labels.h"
#include "eval/evaluation.h"

namespace handtrack::eval {

// The method's hand of `side` in a frame, or nullptr when it gave none. A frame without a
// side (a method that does not say) is taken as a right hand: the single-hand labels of a
// two-hand sequence are the right hand's.
const Fingertips* HandTips(const MethodFrame& frame, HandSide side);

// Fills run.hands, one per labelled hand (right before left), each hand's errors, scores
// and overlap split. overlap_px: one count per frame, or empty (every frame apart).
void ScoreHands(const std::vector<datasets::HandLabels>& hands, const std::vector<int>& overlap_px,
                SequenceRun& run);

// The scores of run.hands from their errors (set already): ScoreHands' last step, and all
// of it for a run read back with its errors.
void ScoreHandsFromErrors(const std::vector<int>& overlap_px, SequenceRun& run);

// Frames where the two hands swapped places: each is nearer the other hand's labels than
// its own (both errors known). 0 without two scored hands.
int SwappedFrames(const SequenceRun& run);

// One hand of a method over the two-hand sequences of a run.
struct HandOverall {
  HandSide side = HandSide::kRight;
  int sequences = 0;           // sequences in which the method gave this hand at all
  double mean_error_mm = 0;    // mean of those sequences' means
  double overlap_mean_mm = 0;  // mean over every scored overlap frame of them
  int overlap_frames = 0;
  double apart_mean_mm = 0;  // ... and over every other scored frame
  int apart_frames = 0;
  // overlap_mean_mm / apart_mean_mm; nullopt when either has no frame.
  std::optional<double> overlap_ratio() const {
    if (overlap_frames == 0 || apart_frames == 0 || apart_mean_mm <= 0) return std::nullopt;
    return overlap_mean_mm / apart_mean_mm;
  }
};

// Right, then left; empty when the method ran no two-hand sequence.
std::vector<HandOverall> HandOveralls(const MethodRun& method);

// The side a method tracked a sequence as: its last frame's (hands.side = auto settles
// on it); nullopt when the method does not say or gave no frame.
std::optional<HandSide> TrackedSide(const SequenceRun& run);

// Per method and single-hand sequence whose tracked side differs from the labelled one:
// "sequence S is labelled left; the tracker tracked it as right" (the method "tracker" is
// "the tracker", another its name). sequences[s] goes with every method's sequences[s].
std::vector<std::string> SideWarnings(const std::vector<SequenceInfo>& sequences,
                                      const std::vector<MethodRun>& methods);

}  // namespace handtrack::eval
