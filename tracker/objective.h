// The tracking objective (the paper's Eqs. 3-9), to be maximised over the pose theta:
//
//   E = E_sim - w_c E_col - w_d E_dan - w_l E_lim - w_s E_smo - w_t E_tip
//
// E_sim  Similarity of the image mixture C_I and the projected model C_h:
//        (1 / E(C_I, C_I)) sum_{i in C_I} sum_{j in C_h} Delta(i, j) D_ij, with D_ij the
//        closed-form overlap of two 2D Gaussians and the depth window
//        Delta = max(0, 1 - |d_i - d_j| / (2 sigma_j)). A model Gaussian (centre c, sigma)
//        projects to mu = K c, sigma_px = sigma f / c_z (f = sqrt(fx fy)), d = c_z - sigma.
// E_col  Self-collision: sum over pairs of 3D model Gaussians on different fingers of their
//        3D overlap, divided by E(C_h, C_h), the model's total 3D self-overlap (all pairs,
//        self included) at the rest pose, a constant of the model. Both use each sigma
//        times collision_sigma_scale (kappa): at kappa = 1 fingers lying side by side, as
//        at rest, already overlap by a third of a Gaussian's self-overlap and E_col spreads
//        them apart; a smaller kappa penalises only their interpenetration.
// E_dan  Dangling parts: the mean over model Gaussians of rho(g_j), where g_j is the gap
//        between Gaussian j's 1-sigma sphere and the nearest data point (image Gaussian
//        centres back-projected to 3D), and rho is 0 up to dan_near_mm,
//        ((g - near) / (far - near))^2 up to dan_far_mm and linear beyond. It pulls model
//        parts that float in front of the data, or beside it over empty background, back
//        to it; E_sim alone has no gradient there once the overlap has vanished.
// E_lim  Joint limits: sum over the 20 joint angles of the squared excess over the limits
//        (rad^2).
// E_smo  Temporal smoothness: the mean over the 26 parameters of the squared second
//        difference theta_t - 2 theta_{t-1} + theta_{t-2}, angles in rad, translations in mm
//        times smo_translation_per_mm; for the global rotation, the change of the angular
//        velocity log(R_{t-1}^T R_t) - log(R_{t-2}^T R_{t-1}). Zero without two past poses.
// E_tip  Fingertips found in the data (not the paper's): the frame's geodesic extrema
//        (tip_extrema.h) that no model Gaussian reaches each pull the nearest model
//        fingertip Gaussian (tip_term.cc). Zero without candidates (the first frame).
// With another hand in the context (two hands), E_sim and E_col gain its cross terms
// (other_hand.h).
//
// The gradient is analytic, with respect to a step delta of the pose (hand_pose.h:
// translation and joints added, the global rotation R <- R exp(delta)): per model
// Gaussian the derivative with respect to its centre, then through the kinematic chain.
// Each term is evaluated in its own file, as the table of energy_terms.h lists them.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "tracker/energy_terms.h"
#include "tracker/hand_model.h"
#include "tracker/other_hand.h"
#include "tracker/preprocess.h"

namespace handtrack {

struct ObjectiveTerms {
  // Each term's value, by kEnergyTerms' order (energy_terms.h); 0 when it is switched off.
  std::array<double, kNumEnergyTerms> value{};
  // The value of the term of this key; throws std::out_of_range when there is none.
  double of(std::string_view key) const { return value.at(TermIndex(key)); }
  double col_self = 0;  // E_col without the pairs with the other hand: fingers in each other
  double total = 0;     // with the weights and switches applied
};

// Everything that stays fixed while one frame is optimised.
struct ObjectiveContext {
  const ImageMixture* image = nullptr;
  const CameraIntrinsics* camera = nullptr;
  const HandModel* model = nullptr;
  const ObjectiveOptions* options = nullptr;
  double model_self_overlap = 1;     // E(C_h, C_h) at the rest pose: ModelSelfOverlap(model, kappa)
  std::optional<HandPose> previous;  // theta_{t-1}
  std::optional<HandPose> previous2;      // theta_{t-2}
  const OtherHand* other_hand = nullptr;  // two hands: the other one, held fixed
  // Two hands, hands.occlusion: per model Gaussian the share of it not hidden behind the
  // other hand (1 = in view; OcclusionWeights in other_hand.h), held fixed over the
  // frame's iterations. E_sim's model mixture is C_h = sum_j w_j G_j, and E_dan weighs each
  // Gaussian by w_j: a part hidden behind the other hand is neither owed data nor dangling.
  // Null: every w_j = 1.
  const std::vector<double>* visibility = nullptr;
  // E_tip: fingertip candidates of this frame's data (tip_extrema.h), camera frame (mm).
  const std::vector<Eigen::Vector3d>* tip_extrema = nullptr;
};

// A 3D model Gaussian (centre c, sigma) projected as E_sim defines it: mu = K c,
// sigma_px = sigma f / c_z (f = sqrt(fx fy)), depth c_z - sigma. One closer to the camera
// than 1 mm is not visible and contributes nothing (its other fields are harmless values).
struct ModelProjection {
  bool visible = false;
  double u_px = 0, v_px = 0, sigma_px = 1, depth_mm = 0;
};
inline ModelProjection ProjectModelGaussian(const CameraIntrinsics& camera,
                                            const Eigen::Vector3d& c, double sigma_mm) {
  if (!(c.z() >= 1.0)) return {};
  return {true, camera.fx * c.x() / c.z() + camera.cx, camera.fy * c.y() / c.z() + camera.cy,
          sigma_mm * camera.MeanFocal() / c.z(), c.z() - sigma_mm};
}

// 3D overlap integral of two unnormalised isotropic Gaussians (peak 1).
double Overlap3d(const Eigen::Vector3d& d, double sigma1, double sigma2);

// E(C_h, C_h) at the rest pose, every sigma times sigma_scale.
double ModelSelfOverlap(const HandModel& model, double sigma_scale);

// E from its terms: E_sim - w_c E_col - ... - w_t E_tip, a term that is
// switched off (ObjectiveOptions::terms) weighing 0. The one place the total is written.
double WeightedTotal(const ObjectiveTerms& terms, const ObjectiveOptions& options);

// E and its terms at theta (a term switched off is not evaluated); the gradient dE/dtheta
// when `gradient` is not null.
ObjectiveTerms EvaluateObjective(const ObjectiveContext& context, const HandPose& theta,
                                 HandPose* gradient = nullptr);

// One term's value at theta (kEnergyTerms' index), whether it is switched on or not; what
// it reports besides (E_col: col_self) into `out` when given.
double EvaluateTerm(const ObjectiveContext& context, const HandPose& theta, size_t term,
                    ObjectiveTerms* out = nullptr);

// The same E, written as plainly as possible (one function per term, no shared loops):
// the reference that EvaluateObjective is tested against.
ObjectiveTerms EvaluateObjectiveReference(const ObjectiveContext& context, const HandPose& theta);

}  // namespace handtrack
