// Two hands in one objective: while one hand is optimised, the other's Gaussians are held
// fixed (the tracker alternates between the hands) and enter E through two cross terms.
//
// E_sim  With the model self-term (sim.model_self_term), E(C_h, C_h) becomes the
//        self-overlap of both hands' projected mixture, of which this hand's pose moves
//        2 E(C_h, C_o): this hand pays -2 E(C_h, C_o) / E(C_I, C_I), so data that the other
//        hand explains pays it nothing more. The data are shared between the hands by the
//        objective, not by a split of the image. (The constant E(C_o, C_o) is left out.
//        Without the self-term, the paper's literal E_sim, nothing keeps both hands off
//        the same data.)
// E_col  Gains the 3D overlap of every pair of Gaussians of the two hands, over this
//        hand's model_self_overlap, with the same sigma scale.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tracker/depth_image.h"
#include "tracker/hand_model.h"
#include "tracker/pixel_box.h"

namespace handtrack {

struct OtherHand {
  std::vector<Eigen::Vector3d> centre_in_camera;
  std::vector<double> sigma_mm;
};

OtherHand PosedOtherHand(const HandModel& model, const SkeletonPose& pose);

// The other hand's Gaussians whose projected centres lie in `near`. With `near` the box
// a hand is fitted in (kNearPartGrowth, hand_tracker.h), the ones left out are too far
// from that hand, in the image and so in 3D, for either cross term to see much of them.
OtherHand OtherHandInBox(const OtherHand& other, const CameraIntrinsics& camera,
                         const PixelBox& near);

// hands.occlusion: per Gaussian of `model` posed at theta, the share of it in view: 1 minus
// the summed 2D overlap, each relative to the Gaussian's own (exp(-r^2 / (2 (s_j^2 +
// s_k^2))) 2 s_k^2 / (s_j^2 + s_k^2), at most 1 in all), of the other hand's Gaussians that
// lie wholly in front of it (depth d_k + sigma_k + sigma_j < d_j - sigma_j: out of the pair's
// depth window), clamped to [0, 1].
std::vector<double> OcclusionWeights(const HandModel& model, const HandPose& theta,
                                     const OtherHand& other, const CameraIntrinsics& camera);

}  // namespace handtrack
