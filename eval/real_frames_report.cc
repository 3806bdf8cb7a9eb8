#include "eval/real_frames_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "datasets/file_io.h"
#include "tracker/hand_measurements.h"

namespace handtrack::eval {
namespace {

constexpr const char* kFingerNames[kNumFingers] = {"thumb", "index", "middle", "ring", "little"};

nlohmann::json Vec(const Eigen::VectorXd& v, int decimals) {
  nlohmann::json out = nlohmann::json::array();
  const double scale = std::pow(10.0, decimals);
  for (int i = 0; i < v.size(); ++i) out.push_back(std::round(v[i] * scale) / scale);
  return out;
}

double Round(double x, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(x * scale) / scale;
}

std::string Optional(const std::optional<double>& x, const char* format = "{:.3f}") {
  return x ? fmt::format(fmt::runtime(format), *x) : std::string("-");
}

const RealFrameScore* Find(const std::vector<RealFrameScore>& scores, const RealFrameScore& s) {
  for (const RealFrameScore& x : scores) {
    if (x.sensor == s.sensor && x.frame == s.frame) return &x;
  }
  return nullptr;
}

}  // namespace

nlohmann::json RealFramesJson(const RealFramesRun& run) {
  nlohmann::json frames = nlohmann::json::array();
  for (const RealFrameScore& s : run.frames) {
    nlohmann::json tips = nlohmann::json::object();
    for (int f = 0; f < kNumFingers; ++f) {
      tips[kFingerNames[f]] = {{"camera_mm", Vec(s.tips_mm[f], 1)},
                               {"pixel", Vec(s.tips_px[f], 1)}};
    }
    nlohmann::json j = {
        {"sensor", s.sensor},
        {"frame", s.frame},
        {"range_mm", {s.near_mm, s.far_mm}},
        {"lost", s.lost},
        {"image_gaussians", s.image_gaussians},
        {"time_ms", Round(s.time_ms, 1)},
        {"data_iou", Round(s.data_iou, 4)},
        {"mask_iou", s.mask_iou ? nlohmann::json(Round(*s.mask_iou, 4)) : nlohmann::json()},
        {"control_mask_iou",
         s.control_mask_iou ? nlohmann::json(Round(*s.control_mask_iou, 4)) : nlohmann::json()},
        {"fingertips", tips},
        {"tips_in_image", s.tips_in_image},
        {"tips_in_range", s.tips_in_range},
        {"tips_on_data", s.tips_on_data},
        {"user_scales",
         {{"length", s.scales.length},
          {"width", s.scales.width},
          {"depth", s.scales.depth},
          {"sigma", s.scales.sigma},
          {"fingers", s.scales.fingers}}},
        {"side", HandSideName(s.scales.side)},
        {"model_palm_faces_camera", s.model_palm_faces_camera},
        {"palm_faces_camera",
         s.palm_faces_camera ? nlohmann::json(*s.palm_faces_camera) : nlohmann::json()},
        {"theta", Vec(s.theta, 5)}};
    if (const RealFrameScore* b = Find(run.base_config_frames, s)) {
      j["base_config"] = {
          {"lost", b->lost},
          {"image_gaussians", b->image_gaussians},
          {"mask_iou", b->mask_iou ? nlohmann::json(Round(*b->mask_iou, 4)) : nlohmann::json()},
          {"nyu_mean_error_mm",
           b->nyu ? nlohmann::json(Round(b->nyu->mean_error_mm, 2)) : nlohmann::json()}};
    }
    if (s.nyu) {
      nlohmann::json per_tip = nlohmann::json::object();
      for (int f = 0; f < kNumFingers; ++f) {
        per_tip[kFingerNames[f]] = {
            {"label_mm", Vec(s.nyu->label_mm[f], 1)},
            {"error_mm", Round(s.nyu->error_mm[f], 1)},
            {"error_px", Round(s.nyu->error_px[f], 1)},
            {"label_behind_surface_mm",
             std::isfinite(s.nyu->label_behind_surface_mm[f])
                 ? nlohmann::json(Round(s.nyu->label_behind_surface_mm[f], 1))
                 : nlohmann::json()}};
      }
      j["nyu_label"] = {{"mean_error_mm", Round(s.nyu->mean_error_mm, 2)},
                        {"mean_error_px", Round(s.nyu->mean_error_px, 2)},
                        {"fingertips", per_tip}};
    }
    frames.push_back(j);
  }
  return {{"git_revision", run.git_revision},
          {"data_dir", run.data_dir},
          {"data_hash", run.data_hash},
          {"config", run.config},
          {"sensor_overrides", run.sensor_overrides},
          {"frames", frames}};
}

std::string RealFramesMarkdown(const RealFramesRun& run) {
  std::string md = "# Real sensor frames\n\n";
  md += fmt::format(
      "Produced by `handtrack real-frames` at `{}` on `{}` ({}). Each frame is tracked on its "
      "own from the rest-pose initialisation (the tracker's first-frame path: rest-pose "
      "hypotheses on the hand blob, user-model fit, {} iterations), with the project's default "
      "config",
      run.git_revision, run.data_dir, run.data_hash,
      run.config.value("/first_frame_iterations"_json_pointer, 0));
  if (run.sensor_overrides.empty()) {
    md += ".\n\n";
  } else {
    md += " and these per-sensor settings (`<sensor>/tracker.json`):";
    for (const auto& [sensor, overrides] : run.sensor_overrides.items()) {
      md += fmt::format(" {} `{}`;", sensor, overrides.dump());
    }
    md.back() = '.';
    md += "\n\n";
  }
  md +=
      "The tracker never sees the masks or labels. *mask IoU*: the model hand's projected "
      "1-sigma disks (silhouette.h; without the model's forearm Gaussians, since the masks end "
      "at the wrist) against `mask.png`; *control*: the same for the default model's "
      "rest pose with its palm centre at the hand blob's centroid (what doing nothing "
      "scores); *base config only*: the tracker without the sensor's tracker.json; *data IoU*: "
      "the tracker's own, against its range- and forearm-cut data. "
      "Time: the whole first-frame step on one core (of a shared machine: noisy).\n\n"
      "The per-sensor settings were chosen while looking at these frames (there is no other "
      "real data with masks here): the figures are in-sample, and the base-config column "
      "shows what the settings change. Figures: `fig_<sensor>.png` (mask outline green, the "
      "model's projected 1-sigma circles, fingertips as dots, thumb red .. little magenta; "
      "NYU label tips as crosses).\n\n";

  // Frames with a mask.
  bool any_mask = false;
  for (const auto& s : run.frames) any_mask = any_mask || s.mask_iou;
  if (any_mask) {
    md += "## Silhouette IoU against the hand mask\n\n";
    md +=
        "| frame | mask IoU | base config only | control | data IoU | image Gaussians | time (ms) "
        "| scales (l, w, d, s, f) | hand length, palm width (mm) | side |\n";
    md += "|---|---|---|---|---|---|---|---|---|---|\n";
    double sum = 0, min = 1, base_sum = 0, control_sum = 0;
    int n = 0, base_n = 0;
    std::map<std::string, std::vector<double>> length_mm;  // per sensor, of the fitted models
    for (const auto& s : run.frames) {
      if (!s.mask_iou) continue;
      const RealFrameScore* b = Find(run.base_config_frames, s);
      std::optional<double> base_iou;
      if (b != nullptr && b->mask_iou.has_value()) base_iou = b->mask_iou.value();
      const HandMeasurements hand = MeasureHandModel(MakeHandModel(s.scales));
      md += fmt::format(
          "| {}/{} | {:.3f} | {} | {} | {:.3f} | {} | {:.0f} | {:.2f}, {:.2f}, {:.2f}, {:.2f}, "
          "{:.2f} | {:.0f}, {:.0f} | {} |\n",
          s.sensor, s.frame, *s.mask_iou, Optional(base_iou), Optional(s.control_mask_iou),
          s.data_iou, s.image_gaussians, s.time_ms, s.scales.length, s.scales.width, s.scales.depth,
          s.scales.sigma, s.scales.fingers, hand.hand_length_mm, hand.palm_width_mm,
          HandSideName(s.scales.side));
      length_mm[s.sensor].push_back(hand.hand_length_mm);
      sum += *s.mask_iou, min = std::min(min, *s.mask_iou), ++n;
      control_sum += s.control_mask_iou.value_or(0);
      if (base_iou) base_sum += *base_iou, ++base_n;
    }
    md += fmt::format("\nMean mask IoU {:.3f}, lowest {:.3f} ({} frames); control {:.3f}", sum / n,
                      min, n, control_sum / n);
    if (base_n > 0) md += fmt::format("; with the base config only {:.3f}", base_sum / base_n);
    md +=
        ". The fitted models' hand length (wrist to middle fingertip, "
        "tracker/hand_measurements.h), the least and the most of each sensor's frames (of one "
        "user, the same hand):";
    for (const auto& [sensor, mm] : length_mm)
      md += fmt::format(" {} {:.0f}-{:.0f} mm;", sensor, *std::min_element(mm.begin(), mm.end()),
                        *std::max_element(mm.begin(), mm.end()));
    md.back() = '.';
    md += "\n\n";
  }

  md += "## All frames\n\n";
  md +=
      "*tips on data*: fingertips with measured depth within 15 mm of them (across the image) "
      "and 40 mm (in depth); the others float off the hand.\n\n";
  md +=
      "| frame | range (mm) | lost | image Gaussians | tips in image | tips in range | tips on "
      "data | data IoU | time (ms) | facing the camera: model (labelled) |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|\n";
  int facing_labelled = 0, facing_right = 0;
  auto side_name = [](bool palm) { return palm ? "palm" : "back"; };
  for (const auto& s : run.frames) {
    std::string off;
    for (int f = 0; f < kNumFingers; ++f) {
      if (!s.tip_on_data[f]) off += std::string(off.empty() ? " (off: " : ", ") + kFingerNames[f];
    }
    if (!off.empty()) off += ")";
    std::string facing = side_name(s.model_palm_faces_camera);
    if (s.palm_faces_camera) {
      const bool right = *s.palm_faces_camera == s.model_palm_faces_camera;
      facing += fmt::format(" ({}{})", side_name(*s.palm_faces_camera), right ? "" : ": wrong");
      ++facing_labelled, facing_right += right;
    }
    md += fmt::format(
        "| {}/{} | {:.0f}-{:.0f} | {} | {} | {} | {} | {}/5{} | {:.3f} | {:.0f} | {} |\n", s.sensor,
        s.frame, s.near_mm, s.far_mm, s.lost ? "yes" : "no", s.image_gaussians,
        s.tips_in_image ? "yes" : "no", s.tips_in_range ? "yes" : "no", s.tips_on_data, off,
        s.data_iou, s.time_ms, facing);
  }
  if (facing_labelled > 0)
    md += fmt::format(
        "\nThe side of the hand facing the camera as labelled (`facing.txt`, from the colour "
        "frames) on {} of {} frames; of a hand of the known side, a wrong side puts the thumb "
        "on the wrong side.\n",
        facing_right, facing_labelled);

  md +=
      "\n## Fingertips found\n\nCamera frame (x right, y down, z forward), mm, and pixel (u, "
      "v).\n\n";
  md += "| frame | thumb | index | middle | ring | little |\n|---|---|---|---|---|---|\n";
  for (const auto& s : run.frames) {
    md += fmt::format("| {}/{} |", s.sensor, s.frame);
    for (int f = 0; f < kNumFingers; ++f) {
      md += fmt::format(" ({:.0f}, {:.0f}, {:.0f}) mm<br>({:.0f}, {:.0f}) px |", s.tips_mm[f].x(),
                        s.tips_mm[f].y(), s.tips_mm[f].z(), s.tips_px[f].x(), s.tips_px[f].y());
    }
    md += "\n";
  }

  for (const auto& s : run.frames) {
    if (!s.nyu) continue;
    md += fmt::format("\n## {}/{}: fingertips against the NYU label\n\n", s.sensor, s.frame);
    md +=
        "The label's fingertip joints (u, v, d unprojected with the NYU intrinsics) are joints "
        "of NYU's fitted hand model, inside the finger (the last row: how far each lies behind "
        "the measured surface at its pixel), while the model's fingertip is the point of its "
        "fingertip sphere nearest the camera: part of the error is this difference of "
        "definitions.\n\n";
    md += "| | thumb | index | middle | ring | little | mean |\n|---|---|---|---|---|---|---|\n";
    md += "| error (mm) |";
    for (int f = 0; f < kNumFingers; ++f) md += fmt::format(" {:.1f} |", s.nyu->error_mm[f]);
    md += fmt::format(" {:.1f} |\n| error (px) |", s.nyu->mean_error_mm);
    for (int f = 0; f < kNumFingers; ++f) md += fmt::format(" {:.1f} |", s.nyu->error_px[f]);
    md += fmt::format(" {:.1f} |\n| label behind surface (mm) |", s.nyu->mean_error_px);
    for (int f = 0; f < kNumFingers; ++f)
      md += fmt::format(" {:.1f} |", s.nyu->label_behind_surface_mm[f]);
    md += " |\n";
  }
  return md;
}

void WriteRealFramesReport(const RealFramesRun& run, const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    throw std::runtime_error(
        fmt::format("{}: cannot create the output folder: {}", out_dir.string(), ec.message()));
  }
  datasets::WriteFileAtomically(out_dir / "report.json", RealFramesJson(run).dump(2) + "\n");
  datasets::WriteFileAtomically(out_dir / "report.md", RealFramesMarkdown(run));
}

}  // namespace handtrack::eval
