// The benchmark's ground-truth points (5 fingertips, then the palm centre), defined on the
// subject's visible surface as the Dexter 1 annotators marked them on the depth image:
// each is where the camera ray through a landmark (the centre of a digit's end sphere, the
// palm landmark mid-palm) first meets that part's own surface (the digit's distal capsule,
// the palm box). Only the part's own surface counts, so that a point does not jump to
// whatever happens to lie in front of it.
#pragma once

#include <Eigen/Core>
#include <array>

#include "datasets/synth/subject_hand.h"

namespace handtrack::datasets {

std::array<Eigen::Vector3d, kDigits + 1> GroundTruthPoints(const SubjectHand& subject,
                                                           const PosedSubject& posed);

// How far behind its surface point each landmark lies when the part faces the camera:
// the end sphere's radius, the palm box's half thickness (for fitting labels).
std::array<double, kDigits + 1> LandmarkDepthsMm(const SubjectHand& subject);

}  // namespace handtrack::datasets
