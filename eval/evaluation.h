// The batch runner: decodes each frame of a sequence once, runs every method on it and
// scores the methods against the labels.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "datasets/dexter_reader.h"
#include "datasets/label_axes.h"
#include "eval/failure_kinds.h"
#include "eval/method.h"
#include "eval/metrics.h"

namespace handtrack::eval {

// One hand of a two-hand sequence, a method's frames scored against that side's labels
// (hand_scores.h).
struct HandRun {
  HandSide side = HandSide::kRight;
  // Per frame the method's hand of this side against this side's labels; nullopt where
  // the frame has no valid label of it or the method gave no hand of this side.
  std::vector<std::optional<double>> errors_mm;
  // The same hand against the other labelled hand's labels (two labelled hands; else
  // empty): a hand nearer the other's labels than its own has swapped places with it.
  std::vector<std::optional<double>> other_side_errors_mm;
  // Per frame how this hand failed (failure_kinds.h; kNone where it did not or is unscored).
  std::vector<FailureKind> failure_kinds;
  int reported_frames = 0;  // frames in which the method gave a hand of this side
  SequenceScore score;      // every frame
  SequenceScore overlap;    // the frames where the hands overlap (hands_overlap_px > 0)
  SequenceScore apart;      // the others
};

struct SequenceRun {
  std::string name;
  std::vector<MethodFrame> frames;
  nlohmann::json info;                                              // MethodOutput::info
  std::vector<std::optional<double>> errors_mm;                     // per frame, nullopt = no label
  std::vector<std::array<std::optional<double>, 5>> tip_errors_mm;  // per frame and finger
  std::vector<FailureKind> failure_kinds;  // per frame, of the same hand (failure_kinds.h)
  // The errors above are of the method's own hand of each frame (MethodFrame::side)
  // against the labels of its side, or without a side the single-hand labels.
  // A two-hand sequence: each labelled hand, right then left; empty for one hand.
  std::vector<HandRun> hands;
  // Per frame the model silhouette's IoU against the sequence's hand mask (ScoreHandMasks,
  // track_outputs.h); empty without masks, nullopt for a frame without a model pose.
  std::vector<std::optional<double>> mask_iou;
  // The same over the pixels that do not show the held object (silhouette.h's
  // SilhouetteIoUOutside), when the sequence also has object masks; else empty.
  std::vector<std::optional<double>> visible_mask_iou;
  SequenceScore score;
};

struct MethodRun {
  std::string name;
  std::string description;  // Method::description
  nlohmann::json config;
  std::vector<SequenceRun> sequences;
  OverallScore overall;
};

struct SequenceInfo {
  std::string name;
  datasets::AxisCheck axis_check;
  std::vector<std::string> warnings;
  int label_frames = 0;  // frames of labels read (after --max-frames and the depth's count)
  std::vector<HandSide> labelled_sides;  // Sequence::hands' sides, right before left
  std::vector<int> hands_overlap_px;     // Sequence::hands_overlap_px; empty when absent
  bool two_hands() const { return labelled_sides.size() == 2; }
};

// A method's run of a sequence that an earlier run finished (read back by
// eval/sequence_result.h), with the facts of the sequence as that run read them.
struct FinishedRun {
  SequenceInfo sequence;
  SequenceRun run;  // scored
};

struct EvalOptions {
  std::filesystem::path data_dir;
  std::vector<std::string> sequences;  // empty: every sequence folder under data_dir
  datasets::SequenceOptions read;      // label axes override, frame limit
  // No labels (`handtrack track`): the sequences are read by datasets/depth_sequence.h
  // (the Dexter 1 layout or a plain folder of depth PNGs), the methods run, nothing is
  // scored (the runs' errors stay empty, their scores zero).
  bool depth_only = false;
  std::filesystem::path source_dir;  // source tree, for the git revision
  bool progress = true;              // a progress line on stderr
  // Threads (0 = one per core): sequences run at once, and with fewer sequences than
  // threads, groups of the methods too. Results do not depend on it; frame times are
  // measured per frame inside each sequence's thread.
  int threads = 0;

  // Resuming an interrupted run (batch.h): finished[k] holds method k's runs that an
  // earlier run finished, by sequence name. A sequence runs only for the methods without
  // one, and is not read at all when every method has one.
  std::vector<std::map<std::string, FinishedRun>> finished;
  // Called as soon as method k has finished a sequence and it is scored (not for the runs
  // in `finished`), on that sequence's thread, so possibly for two sequences at once: to
  // make the run durable.
  std::function<void(size_t k, const SequenceInfo& sequence, const SequenceRun& run)> on_finished;
  // The dataset's hash when the caller has it already (a batch needs it before the run,
  // for the runs it resumes): not computed again.
  std::string dataset_hash;
};

// Where the methods' fingertips came from when a run scores files that another program
// wrote (handtrack score, eval/score.h) instead of running methods.
struct PredictionSource {
  std::filesystem::path dir;         // <dir>/<sequence>.txt
  std::array<int, 5> tips_1based{};  // joints that are thumb .. little tip
  datasets::LabelAxes axes{};        // of the predictions relative to the labels
};

// The pictures of one sequence (pictures.h), paths relative to the output folder; empty
// when not drawn.
struct SequencePictures {
  std::string sequence;
  std::string gallery;          // pictures/<seq>_gallery.png
  std::string animation;        // pictures/<seq>.gif
  std::string shows;            // what the gallery holds, for the report
  std::string animation_shows;  // e.g. "every 4th frame at 10 fps"
  std::string overlap_gallery;  // pictures/<seq>_overlap.png, two hands only
  std::string overlap_shows;
};

struct EvalRun {
  std::string dataset;                                     // folder name of data_dir
  std::string dataset_hash;                                // DatasetHash(data_dir)
  nlohmann::json dataset_info = nlohmann::json::object();  // DatasetInfo(data_dir)
  std::string git;
  int threads = 1;  // threads the sequences ran on (resumed: as many as one uninterrupted run)
  std::vector<SequenceInfo> sequences;
  std::vector<std::string> warnings;  // of the run as a whole (per sequence: SequenceInfo)
  std::vector<MethodRun> methods;     // the first is the primary method of summary.json
  // The paper's figures (results/paper_dexter1.json), shown beside ours; may be empty.
  nlohmann::json paper = nlohmann::json::object();
  // htrack scored on the real Dexter 1 (results/htrack_dexter1/summary.json, written by
  // handtrack score), shown beside ours; may be empty.
  nlohmann::json htrack = nlohmann::json::object();
  std::optional<PredictionSource> predictions;  // set by ScorePredictions
  std::vector<SequencePictures> pictures;       // linked from report.md when there are any
};

// Throws datasets::DataError before any work when a sequence cannot be found or, unless
// depth_only, has no label file (the message points to `handtrack track`).
EvalRun RunEvaluation(const EvalOptions& options, const std::vector<Method>& methods);

// A method's frames of a sequence against its labels: fills errors_mm, tip_errors_mm and
// score. Frame f is scored against labels[f]; labels beyond the frames are not scored.
void ScoreSequenceRun(const std::vector<datasets::LabelFrame>& labels, SequenceRun& run);

// The same against a sequence's hands (Sequence::hands): each frame's own hand against the
// labels of its side (MethodFrame::side; a frame without a side, or of a side that is not
// labelled, against `primary`, the single-hand labels); of two hands also `hands`
// (hand_scores.h).
void ScoreSequenceRun(const std::vector<datasets::HandLabels>& hands,
                      const std::vector<datasets::LabelFrame>& primary,
                      const std::vector<int>& hands_overlap_px, SequenceRun& run);

// Fills score from errors_mm (one per frame, already set) and the frames' times: the last
// step of ScoreSequenceRun, and all of it for a run read back with its errors.
void ScoreFromErrors(SequenceRun& run);

// The method's overall score from its scored sequences.
void ScoreMethodRun(MethodRun& method);

}  // namespace handtrack::eval
