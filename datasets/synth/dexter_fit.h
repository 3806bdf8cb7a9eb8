// A benchmark subject performing a real Dexter 1 sequence (synthdexter, synthtwohands): the
// vendored labels converted to the canonical camera axes (x and y negated: see
// datasets/dexter1_annotations/PROVENANCE.md), markers that were not annotated
// interpolated from the neighbouring frames, and the subject fitted to them frame by frame,
// each from the last, with its own kinematics (label_ik.h).
#pragma once

#include <array>
#include <filesystem>
#include <vector>

#include "datasets/label_axes.h"
#include "datasets/synth/label_ik.h"

namespace handtrack::datasets {

// Dexter 1's labels, read as (x, y, z), are a right hand with the palm towards the camera
// in a frame with x left and y up; negating x and y gives the canonical OpenCV axes and
// keeps it a right hand.
inline constexpr LabelAxes kDexterLabelAxes = LabelAxes::kNegateXY;

struct DexterFit {
  std::vector<SubjectPose> poses;    // one per frame
  std::vector<double> residuals_mm;  // per frame with an annotated marker: mean distance to them
  int frames_at_limit = 0;           // frames with a joint component held by a limit
  std::array<int, kNumSubjectDofs> dof_at_limit{};  // per component (SubjectDofs order)
};

// The first max_frames frames (-1 = all) of the Pos3D file `label_file`.
DexterFit FitDexterSequence(const SubjectHand& subject, const std::filesystem::path& label_file,
                            int max_frames, const LabelIkOptions& ik);

}  // namespace handtrack::datasets
