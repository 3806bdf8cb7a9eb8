#include "eval/pictures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <set>

#include "datasets/depth_sequence.h"
#include "datasets/file_io.h"
#include "datasets/png_io.h"
#include "eval/frame_drawing.h"
#include "eval/gif_writer.h"
#include "eval/parallel.h"

namespace handtrack::eval {
namespace fs = std::filesystem;
namespace {

// The sequence as the run read it: the same frames (and, for an eval, labels).
datasets::Sequence ReadAgain(const EvalOptions& options, const std::string& name) {
  if (options.depth_only) {
    return datasets::ReadDepthSequence(datasets::FindRecording(options.data_dir), name,
                                       options.read);
  }
  return datasets::ReadSequence(options.data_dir, name, options.read);
}

// n frames evenly spaced over [0, count), first and last included.
std::vector<size_t> EvenlySpaced(size_t count, int n) {
  std::vector<size_t> frames;
  if (count == 0 || n <= 0) return frames;
  if (n == 1 || count == 1) return {0};
  for (int i = 0; i < n; ++i) {
    const size_t f = static_cast<size_t>(std::llround(double(i) * (count - 1) / (n - 1)));
    if (frames.empty() || frames.back() != f) frames.push_back(f);
  }
  return frames;
}

// The labels of `side` in frame f: of that side's hand when the sequence labels it, else
// the single-hand labels (a method's hand without a side, or of another side, is scored
// against those: evaluation.h).
const datasets::LabelFrame* LabelsOf(const datasets::Sequence& seq, std::optional<HandSide> side,
                                     size_t f) {
  for (const datasets::HandLabels& h : seq.hands) {
    if (side && h.side == *side && f < h.frames.size()) return &h.frames[f];
  }
  return f < seq.labels.size() ? &seq.labels[f] : nullptr;
}

std::array<std::optional<Eigen::Vector2d>, 5> TrueTipsPx(const CameraIntrinsics& camera,
                                                         const datasets::LabelFrame* labels) {
  std::array<std::optional<Eigen::Vector2d>, 5> px;
  if (!labels) return px;
  for (int k = 0; k < 5; ++k) {
    if (labels->valid[k]) px[k] = camera.Project(labels->point_mm[k]);
  }
  return px;
}

FrameDrawing Drawing(const datasets::Sequence& seq, const SequenceRun& run, size_t f,
                     const DepthImage& depth, const PictureOptions& o) {
  const MethodFrame& m = run.frames[f];
  FrameDrawing d;
  d.depth = &depth;
  d.near_mm = o.near_mm, d.far_mm = o.far_mm;
  d.model = m.model;
  d.tips_px = ProjectTips(m.tips_in_camera, seq.camera);
  d.true_tips_px = TrueTipsPx(seq.camera, LabelsOf(seq, m.side, f));
  if (m.second_hand && m.side) {
    const HandSide other = OtherSide(*m.side);
    const bool labelled = std::any_of(seq.hands.begin(), seq.hands.end(),
                                      [&](const auto& h) { return h.side == other; });
    d.second_hand =
        DrawnHand{m.second_hand->model, ProjectTips(m.second_hand->tips_in_camera, seq.camera),
                  labelled ? TrueTipsPx(seq.camera, LabelsOf(seq, other, f))
                           : std::array<std::optional<Eigen::Vector2d>, 5>{}};
  }
  return d;
}

// What a caption says of frame f besides its number: the error or the IoU, and flags.
std::string FrameFacts(const SequenceRun& run, size_t f) {
  const MethodFrame& m = run.frames[f];
  std::string facts;
  if (!run.hands.empty()) {  // two hands: each hand's error
    for (const HandRun& h : run.hands) {
      if (f < h.errors_mm.size() && h.errors_mm[f])
        facts +=
            fmt::format("  {} {:.1f} mm", h.side == HandSide::kLeft ? "L" : "R", *h.errors_mm[f]);
    }
  } else if (f < run.errors_mm.size() && run.errors_mm[f]) {
    facts += fmt::format("  {:.1f} mm", *run.errors_mm[f]);
  } else if (m.silhouette_iou) {
    facts += fmt::format("  IoU {:.2f}", *m.silhouette_iou);
  }
  if (m.lost) facts += "  LOST";
  if (m.reinitialised) facts += "  re-init";
  return facts;
}

SequencePictures Draw(const SequenceRun& run, const EvalOptions& options, const fs::path& out_dir,
                      const PictureOptions& o) {
  const datasets::Sequence seq = ReadAgain(options, run.name);
  const bool scored = !options.depth_only;
  const CameraIntrinsics& camera = seq.camera;
  SequencePictures pictures;
  pictures.sequence = run.name;
  if (run.frames.empty()) return pictures;

  // The gallery.
  const std::vector<GalleryFrame> chosen = GalleryFrames(run, scored, o);
  std::vector<cv::Mat> tiles;
  for (const GalleryFrame& g : chosen) {
    const DepthImage depth = datasets::ReadSequenceFrame(seq, g.frame);
    FrameDrawing d = Drawing(seq, run, g.frame, depth, o);
    d.caption = fmt::format("{} {}{}{}", run.name, g.frame, FrameFacts(run, g.frame),
                            g.why == "even" || g.why == "re-init" ? "" : "  (" + g.why + ")");
    tiles.push_back(
        DrawFrame(d, camera, double(scored ? o.tile_width : o.track_tile_width) / camera.width));
  }
  pictures.gallery = "pictures/" + run.name + "_gallery.png";
  const cv::Mat sheet = TileSheet(tiles, scored ? o.columns : o.track_columns);
  datasets::WriteBgrPng(out_dir / pictures.gallery, sheet.cols, sheet.rows, sheet.ptr<uint8_t>(),
                        sheet.step);
  // Two hands: a gallery of the frames where they overlap in the image.
  std::vector<size_t> overlap;
  for (size_t f = 0; f < run.frames.size() && f < seq.hands_overlap_px.size(); ++f)
    if (seq.hands_overlap_px[f] > 0) overlap.push_back(f);
  if (seq.hands.size() == 2 && !overlap.empty()) {
    std::vector<cv::Mat> overlap_tiles;
    const std::vector<size_t> shown = EvenlySpaced(overlap.size(), o.overlap_frames);
    for (size_t i : shown) {
      const size_t f = overlap[i];
      const DepthImage depth = datasets::ReadSequenceFrame(seq, f);
      FrameDrawing d = Drawing(seq, run, f, depth, o);
      d.caption = fmt::format("{} {}{}  overlap {} px", run.name, f, FrameFacts(run, f),
                              seq.hands_overlap_px[f]);
      overlap_tiles.push_back(DrawFrame(d, camera, double(o.tile_width) / camera.width));
    }
    pictures.overlap_gallery = "pictures/" + run.name + "_overlap.png";
    const cv::Mat overlap_sheet = TileSheet(overlap_tiles, o.columns);
    datasets::WriteBgrPng(out_dir / pictures.overlap_gallery, overlap_sheet.cols,
                          overlap_sheet.rows, overlap_sheet.ptr<uint8_t>(), overlap_sheet.step);
    pictures.overlap_shows =
        fmt::format("{} of the {} frames where the hands overlap in the image, evenly spaced",
                    shown.size(), overlap.size());
  }
  int worst = 0, even = 0, reinits_shown = 0, reinits = 0;
  for (const GalleryFrame& g : chosen) {
    worst += g.why.rfind("worst", 0) == 0, even += g.why == "even",
        reinits_shown += g.why == "re-init";
  }
  for (const MethodFrame& m : run.frames) reinits += m.reinitialised;
  pictures.shows =
      scored ? fmt::format(
                   "the {} worst frames by fingertip error (at least {} frames apart) and "
                   "{} evenly spaced ones",
                   worst, o.worst_gap_frames, even)
      : reinits_shown == reinits
          ? fmt::format("{} evenly spaced frames and the {} re-initialisations", even, reinits)
          : fmt::format(
                "{} evenly spaced frames and {} of the {} re-initialisations, evenly chosen "
                "among them (diagnostics.csv lists all)",
                even, reinits_shown, reinits);
  // The animation.
  const double scale = std::min(1.0, double(o.animation_width) / camera.width);
  const cv::Size size(static_cast<int>(std::lround(camera.width * scale)),
                      static_cast<int>(std::lround(camera.height * scale)));
  pictures.animation = "pictures/" + run.name + ".gif";
  pictures.animation_shows =
      fmt::format("one frame in {}, at {} fps", o.animation_step, o.animation_fps);
  GifWriter gif(out_dir / pictures.animation, size.width, size.height,
                static_cast<int>(std::lround(100.0 / o.animation_fps)));
  for (size_t f = 0; f < run.frames.size(); f += o.animation_step) {
    const DepthImage depth = datasets::ReadSequenceFrame(seq, f);
    FrameDrawing d = Drawing(seq, run, f, depth, o);
    d.caption = fmt::format("{} {}{}", run.name, f, FrameFacts(run, f));
    cv::Mat frame = DrawFrame(d, camera, scale, /*antialiased=*/false);
    if (frame.size() != size) cv::resize(frame, frame, size, 0, 0, cv::INTER_NEAREST);
    gif.Add(frame);
  }
  gif.Close();
  return pictures;
}

}  // namespace

std::vector<GalleryFrame> GalleryFrames(const SequenceRun& run, bool scored,
                                        const PictureOptions& o) {
  const size_t n = run.frames.size();
  std::vector<GalleryFrame> chosen;
  if (scored) {
    std::vector<size_t> order;
    for (size_t f = 0; f < n && f < run.errors_mm.size(); ++f)
      if (run.errors_mm[f]) order.push_back(f);
    // Worst first; ties by frame, so that the choice is the same on every machine.
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return *run.errors_mm[a] > *run.errors_mm[b]; });
    std::vector<size_t> worst;
    for (size_t f : order) {
      if (static_cast<int>(worst.size()) >= o.worst_frames) break;
      const bool near = std::any_of(worst.begin(), worst.end(), [&](size_t w) {
        return (f > w ? f - w : w - f) < static_cast<size_t>(o.worst_gap_frames);
      });
      if (!near) worst.push_back(f);
    }
    for (size_t i = 0; i < worst.size(); ++i)
      chosen.push_back({worst[i], fmt::format("worst {}", i + 1)});
    for (size_t f : EvenlySpaced(n, o.even_frames_eval)) {
      if (std::find(worst.begin(), worst.end(), f) == worst.end()) chosen.push_back({f, "even"});
    }
    return chosen;
  }
  std::vector<size_t> reinits;
  for (size_t f = 0; f < n; ++f)
    if (run.frames[f].reinitialised) reinits.push_back(f);
  std::set<size_t> shown;
  for (size_t i : EvenlySpaced(reinits.size(), std::min<int>(o.max_reinit_frames, reinits.size())))
    shown.insert(reinits[i]);
  std::set<size_t> even;
  for (size_t f : EvenlySpaced(n, o.even_frames_track)) even.insert(f);
  for (size_t f = 0; f < n; ++f) {
    if (shown.count(f)) {
      chosen.push_back({f, "re-init"});
    } else if (even.count(f)) {
      chosen.push_back({f, "even"});
    }
  }
  return chosen;
}

std::string PicturesMarkdown(const std::vector<SequencePictures>& pictures) {
  std::string md;
  for (const SequencePictures& p : pictures) {
    if (p.gallery.empty()) continue;
    md +=
        fmt::format("### {}\n\nGallery: {}. Animation ({}): [{}]({}).\n\n![{} gallery]({})\n\n",
                    p.sequence, p.shows, p.animation_shows,
                    fs::path(p.animation).filename().string(), p.animation, p.sequence, p.gallery);
    if (!p.overlap_gallery.empty())
      md += fmt::format("Overlap gallery: {}.\n\n![{} overlap gallery]({})\n\n", p.overlap_shows,
                        p.sequence, p.overlap_gallery);
  }
  if (md.empty()) return md;
  return "## Pictures\n\nDepth in grey (near white), the model's Gaussians as projected 1-sigma "
         "circles (palm white; thumb, index, middle, ring, little red, orange, yellow, cyan, "
         "magenta), its fingertips as dots, the true fingertips (when labelled) as crosses; "
         "captions give the frame (0-based) and its error (of two hands: each hand's, R and L) or "
         "the tracker's silhouette IoU. Two hands: both drawn alike, each with the true "
         "fingertips of its side.\n\n" +
         md;
}

std::vector<SequencePictures> WritePictures(const EvalRun& run, const EvalOptions& options,
                                            const fs::path& out_dir,
                                            const PictureOptions& pictures) {
  if (run.methods.empty()) return {};
  datasets::CreateFolder(out_dir / "pictures");
  // A GIF takes seconds to encode: the likeliest file for a kill to leave half-written.
  datasets::RemoveStaleTemporaryFiles(out_dir / "pictures");
  const MethodRun& primary = run.methods.front();
  std::vector<SequencePictures> out(primary.sequences.size());
  RunParallel(static_cast<int>(out.size()), pictures.threads,
              [&](int s) { out[s] = Draw(primary.sequences[s], options, out_dir, pictures); });
  return out;
}

}  // namespace handtrack::eval
