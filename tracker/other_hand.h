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

#include "tracker/hand_model.h"

namespace handtrack {

struct OtherHand {
  std::vector<Eigen::Vector3d> centre_in_camera;
  std::vector<double> sigma_mm;
};

OtherHand PosedOtherHand(const HandModel& model, const SkeletonPose& pose);

}  // namespace handtrack
