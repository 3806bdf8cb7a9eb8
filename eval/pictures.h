// Pictures of what happened in a run, per sequence, of its primary (first) method:
//   pictures/<seq>_gallery.png  a gallery of frames drawn by frame_drawing.h: for an eval
//                               the worst frames by fingertip error and a few evenly
//                               spaced ones, with the true fingertips; for a run without
//                               labels (track) evenly spaced frames and every
//                               re-initialisation. Each caption: the frame (0-based) and
//                               its error or silhouette IoU.
//   pictures/<seq>.gif          every animation_step-th frame of the depth with the model
//                               over it (gif_writer.h).
//   pictures/<seq>_overlap.png  of a two-hand sequence: frames where the hands overlap in
//                               the image (hands_overlap_px > 0), evenly spaced among them.
// A method that gives two hands has both drawn.
// The poses come from the run (MethodFrame::model); only the frames drawn are decoded
// again, so that the pictures cost a small part of the run. Deterministic: the same run
// gives the same bytes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "eval/evaluation.h"

namespace handtrack::eval {

struct PictureOptions {
  int worst_frames = 6;
  // The worst frames lie at least this far apart: one failure over many frames would
  // otherwise fill the gallery with near copies of one picture.
  int worst_gap_frames = 10;
  int even_frames_eval = 4;
  int even_frames_track = 8;
  // A track gallery shows at most this many re-initialisations, evenly chosen among them
  // when there are more (the report says how many of how many; diagnostics.csv has all):
  // on the real sequences a quarter of the frames re-initialise.
  int max_reinit_frames = 30;
  int columns = 5;
  int tile_width = 400;  // eval gallery tiles, px
  int track_columns = 6;
  int track_tile_width = 320;  // track gallery tiles, px (many more of them)
  int overlap_frames = 10;     // two hands: frames of the overlap gallery
  int animation_step = 4;
  int animation_fps = 10;
  int animation_width = 320;           // larger frames are downscaled to this width
  double near_mm = 150, far_mm = 600;  // the grey ramp: the primary method's range cut
  int threads = 0;                     // sequences drawn at once; 0 = one per core
};

// Draws the pictures of every sequence of `run` (which RunEvaluation(options, ...) made)
// into out_dir/pictures/ and returns what it wrote, in the run's sequence order. Throws
// what reading a frame throws (datasets::DataError) and std::runtime_error naming a file
// that cannot be written.
std::vector<SequencePictures> WritePictures(const EvalRun& run, const EvalOptions& options,
                                            const std::filesystem::path& out_dir,
                                            const PictureOptions& pictures = {});

// A "## Pictures" section for a report.md beside the pictures: per sequence its gallery
// (shown) and its animation (linked). Empty when there are none.
std::string PicturesMarkdown(const std::vector<SequencePictures>& pictures);

struct GalleryFrame {
  size_t frame = 0;
  std::string why;  // "worst 1" .. , "even", "re-init"
};

// The frames a gallery shows. Scored: the worst_frames worst by error (worst first), at
// least worst_gap_frames apart, then even_frames_eval evenly spaced ones not among them.
// Not scored: even_frames_track evenly spaced frames and the frames where the method
// re-initialised (at most max_reinit_frames of them, evenly chosen), in frame order.
std::vector<GalleryFrame> GalleryFrames(const SequenceRun& run, bool scored,
                                        const PictureOptions& options);

}  // namespace handtrack::eval
