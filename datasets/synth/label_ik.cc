#include "datasets/synth/label_ik.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

#include "datasets/synth/ground_truth_points.h"

namespace handtrack::datasets {
namespace {

// A label on the visible surface of a part lies on the camera ray through the part's
// landmark, about `depth_mm` in front of it.
Eigen::Vector3d InnerPoint(const Eigen::Vector3d& surface_point, double depth_mm) {
  return surface_point * (surface_point.norm() + depth_mm) / surface_point.norm();
}

Eigen::Vector3d RotationVector(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd aa(q.normalized());
  double angle = aa.angle();
  if (angle > std::numbers::pi) angle -= 2 * std::numbers::pi;
  return angle * aa.axis();
}

struct Problem {
  const SubjectHand& subject;
  std::array<Eigen::Vector3d, kNumLabelPoints> target;
  std::array<bool, kNumLabelPoints> valid;
  std::optional<SubjectPose> previous;
  const LabelIkOptions& options;

  Eigen::VectorXd Residuals(const SubjectPose& pose) const {
    const PosedSubject posed = PoseSubjectHand(subject, pose);
    const auto& dofs = SubjectDofs();
    std::vector<double> r;
    for (int i = 0; i < kNumLabelPoints; ++i) {
      if (!valid[i]) continue;
      for (int c = 0; c < 3; ++c) r.push_back(posed.landmark_in_camera[i][c] - target[i][c]);
    }
    const double w_rot = options.temporal_weight_mm_per_rad;
    if (previous) {
      const double w_t = options.temporal_weight_translation;
      for (int c = 0; c < 3; ++c)
        r.push_back(w_t * (pose.wrist_in_camera_mm[c] - previous->wrist_in_camera_mm[c]));
      const Eigen::Vector3d turn =
          RotationVector(pose.camera_from_wrist * previous->camera_from_wrist.inverse());
      for (int c = 0; c < 3; ++c) r.push_back(w_rot * turn[c]);
      for (const SubjectDof& dof : dofs)
        r.push_back(w_rot * (DofValue(pose, dof) - DofValue(*previous, dof)));
    }
    for (int d = 1; d < kDigits; ++d) {
      const double pip = pose.joint_rotvec[d][1][kFlexion], dip = pose.joint_rotvec[d][2][kFlexion];
      r.push_back(options.coupling_weight_mm_per_rad * (dip - 2.0 / 3.0 * pip));
      r.push_back(options.abduction_weight_mm_per_rad * pose.joint_rotvec[d][0][kAbduction]);
    }
    r.push_back(options.abduction_weight_mm_per_rad * pose.joint_rotvec[0][0][kTwist]);
    return Eigen::Map<Eigen::VectorXd>(r.data(), static_cast<int>(r.size()));
  }

  // Forward differences in the pose's tangent space (cheap: a pose is 16 transforms).
  Eigen::MatrixXd Jacobian(const SubjectPose& pose, const Eigen::VectorXd& r0) const {
    constexpr double kStep = 1e-6;
    Eigen::MatrixXd jac(r0.size(), kSubjectTangentDim);
    for (int i = 0; i < kSubjectTangentDim; ++i) {
      const SubjectTangent step = SubjectTangent::Unit(i) * kStep;
      jac.col(i) = (Residuals(Retract(pose, step)) - r0) / kStep;
    }
    return jac;
  }
};

// The rest pose (joints at 0) rigidly aligned (Kabsch) to the valid targets.
SubjectPose AlignedRestPose(const Problem& problem) {
  const PosedSubject rest = PoseSubjectHand(problem.subject, SubjectPose());
  std::vector<Eigen::Vector3d> model, data;
  for (int i = 0; i < kNumLabelPoints; ++i) {
    if (!problem.valid[i]) continue;
    model.push_back(rest.landmark_in_camera[i]);
    data.push_back(problem.target[i]);
  }
  SubjectPose pose;
  if (model.size() < 3) {
    if (!data.empty()) pose.wrist_in_camera_mm = data[0] - model[0];
    return pose;
  }
  Eigen::Vector3d mm = Eigen::Vector3d::Zero(), md = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < model.size(); ++k) mm += model[k], md += data[k];
  mm /= model.size();
  md /= data.size();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t k = 0; k < model.size(); ++k) cov += (data[k] - md) * (model[k] - mm).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  const Eigen::Matrix3d rot = svd.matrixU() * d * svd.matrixV().transpose();
  pose.camera_from_wrist = Eigen::Quaterniond(rot);
  pose.wrist_in_camera_mm = md - rot * mm;
  return pose;
}

std::array<bool, kNumSubjectDofs> AtLimit(const SubjectPose& pose) {
  std::array<bool, kNumSubjectDofs> at{};
  for (int i = 0; i < kNumSubjectDofs; ++i) {
    const SubjectDof& dof = SubjectDofs()[i];
    const double v = DofValue(pose, dof);
    at[i] = v <= dof.lo_rad + 1e-9 || v >= dof.hi_rad - 1e-9;
  }
  return at;
}

// How far behind each ground-truth point its landmark lies, along the camera ray: the
// part's radius when it faces the camera, more when it is seen obliquely (a palm side on).
std::array<double, kNumLabelPoints> RayDepthsMm(const SubjectHand& subject,
                                                const SubjectPose& pose) {
  const PosedSubject posed = PoseSubjectHand(subject, pose);
  const auto points = GroundTruthPoints(subject, posed);
  std::array<double, kNumLabelPoints> depth;
  for (int i = 0; i < kNumLabelPoints; ++i)
    depth[i] = (posed.landmark_in_camera[i] - points[i]).norm();
  return depth;
}

}  // namespace

LabelIkResult FitLabels(const SubjectHand& subject, const LabelFrame& labels,
                        const std::optional<SubjectPose>& previous, const LabelIkOptions& options) {
  Problem problem{subject, {}, labels.valid, previous, options};
  int valid_points = 0;
  for (int i = 0; i < kNumLabelPoints; ++i) valid_points += labels.valid[i];
  // The landmarks are fitted to points behind the labels; how far behind depends on the
  // pose, so the fit is repeated (at most 3 times) until those depths settle.
  std::array<double, kNumLabelPoints> depth =
      previous ? RayDepthsMm(subject, *previous) : LandmarkDepthsMm(subject);
  auto set_targets = [&] {
    for (int i = 0; i < kNumLabelPoints; ++i) {
      if (labels.valid[i]) problem.target[i] = InnerPoint(labels.point_mm[i], depth[i]);
    }
  };
  set_targets();
  SubjectPose pose = previous ? *previous : AlignedRestPose(problem);
  for (int pass = 0; pass < 3 && valid_points > 0; ++pass) {
    const int iterations =
        previous || pass > 0 ? options.iterations : options.first_frame_iterations;
    double lambda = 1e-3;
    Eigen::VectorXd r = problem.Residuals(pose);
    Eigen::MatrixXd jac = problem.Jacobian(pose, r);
    double cost = r.squaredNorm();
    for (int it = 0; it < iterations; ++it) {
      const Eigen::MatrixXd jtj = jac.transpose() * jac;
      const Eigen::VectorXd jtr = jac.transpose() * r;
      Eigen::MatrixXd a = jtj;
      a.diagonal() += lambda * jtj.diagonal() + Eigen::VectorXd::Constant(kSubjectTangentDim, 1e-6);
      const SubjectTangent step = a.ldlt().solve(-jtr);
      const SubjectPose candidate = ClampToSubjectLimits(Retract(pose, step));
      const Eigen::VectorXd cand_r = problem.Residuals(candidate);
      const double cand_cost = cand_r.squaredNorm();
      if (cand_cost < cost) {
        const bool converged = cost - cand_cost < 1e-8 * cost;
        pose = candidate, r = cand_r, cost = cand_cost;
        jac = problem.Jacobian(pose, r);
        lambda = std::max(lambda / 3, 1e-9);
        if (converged) break;
      } else {
        lambda *= 4;
        if (lambda > 1e8) break;
      }
    }
    const std::array<double, kNumLabelPoints> settled = RayDepthsMm(subject, pose);
    double change = 0;
    for (int i = 0; i < kNumLabelPoints; ++i)
      change = std::max(change, std::abs(settled[i] - depth[i]));
    depth = settled;
    if (change < 0.2) break;
    set_targets();
  }
  LabelIkResult result;
  result.pose = pose;
  result.surface_points = GroundTruthPoints(subject, PoseSubjectHand(subject, pose));
  result.valid_points = valid_points;
  result.at_limit = AtLimit(pose);
  double sum = 0;
  for (int i = 0; i < kNumLabelPoints; ++i) {
    if (labels.valid[i]) sum += (result.surface_points[i] - labels.point_mm[i]).norm();
  }
  result.mean_residual_mm = valid_points > 0 ? sum / valid_points : 0;
  return result;
}

}  // namespace handtrack::datasets
