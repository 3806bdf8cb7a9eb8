#include "datasets/synth/label_ik.h"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace handtrack::datasets {
namespace {

// Bone-end points that the labels constrain: a label on the visible surface of a sphere
// of radius r lies on the ray to the sphere's centre, |r| further along it.
Eigen::Vector3d InnerPoint(const Eigen::Vector3d& surface_point, double depth_mm) {
  return surface_point * (surface_point.norm() + depth_mm) / surface_point.norm();
}

struct Problem {
  const SubjectHand& subject;
  std::array<Eigen::Vector3d, 6> target;
  std::array<bool, 6> valid;
  std::optional<HandPose> previous;
  const LabelIkOptions& options;

  // Residuals and, when jac != nullptr, their Jacobian.
  Eigen::VectorXd Residuals(const HandPose& theta, Eigen::MatrixXd* jac) const {
    const SkeletonPose pose = ForwardKinematics(subject.skeleton, theta);
    std::vector<double> r;
    std::vector<Eigen::Matrix<double, 1, kNumPoseParams>> rows;
    auto add = [&](double value, const Eigen::Matrix<double, 1, kNumPoseParams>& row) {
      r.push_back(value);
      rows.push_back(row);
    };
    for (int i = 0; i < 6; ++i) {
      if (!valid[i]) continue;
      const int bone = i < 5 ? FingerBone(i, 2) : kPalmBone;
      const Eigen::Vector3d model =
          i < 5 ? pose.tip_in_camera[i]
                : pose.camera_from_bone[kPalmBone] * subject.palm_centre_in_hand;
      const Eigen::Matrix<double, 3, kNumPoseParams> j = PointJacobian(pose, bone, model);
      for (int c = 0; c < 3; ++c) add(model[c] - target[i][c], j.row(c));
    }
    Eigen::Matrix<double, 1, kNumPoseParams> row;
    if (previous) {
      for (int p = 0; p < kNumPoseParams; ++p) {
        const double w =
            p < 3 ? options.temporal_weight_translation : options.temporal_weight_mm_per_rad;
        row.setZero();
        row[p] = w;
        add(w * (theta[p] - (*previous)[p]), row);
      }
    }
    for (int f = kIndex; f <= kLittle; ++f) {
      const int pip = FingerParam(f, 2), dip = FingerParam(f, 3);
      const double w = options.coupling_weight_mm_per_rad;
      row.setZero();
      row[dip] = w;
      row[pip] = -0.7 * w;
      add(w * (theta[dip] - 0.7 * theta[pip]), row);
    }
    for (int f = kIndex; f <= kLittle; ++f) {
      const int abd = FingerParam(f, 0);
      const double w = options.abduction_weight_mm_per_rad;
      row.setZero();
      row[abd] = w;
      add(w * theta[abd], row);
    }
    if (jac) {
      jac->resize(static_cast<int>(rows.size()), kNumPoseParams);
      for (size_t k = 0; k < rows.size(); ++k) jac->row(static_cast<int>(k)) = rows[k];
    }
    return Eigen::Map<Eigen::VectorXd>(r.data(), static_cast<int>(r.size()));
  }
};

HandPose ClampToLimits(HandPose theta) {
  const auto& limits = JointLimits();
  for (int p = kNumGlobalParams; p < kNumPoseParams; ++p) {
    theta[p] = std::clamp(theta[p], limits[p].lo_rad, limits[p].hi_rad);
  }
  return theta;
}

// Rest pose rigidly aligned (Kabsch) to the valid targets.
HandPose AlignedRestPose(const Problem& problem) {
  const SkeletonPose rest = ForwardKinematics(problem.subject.skeleton, HandPose::Zero());
  std::vector<Eigen::Vector3d> model, data;
  for (int i = 0; i < 6; ++i) {
    if (!problem.valid[i]) continue;
    model.push_back(i < 5 ? rest.tip_in_camera[i] : problem.subject.palm_centre_in_hand);
    data.push_back(problem.target[i]);
  }
  HandPose theta = HandPose::Zero();
  if (model.size() < 3) {
    if (!data.empty()) theta.head<3>() = data[0] - model[0];
    return theta;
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
  theta.segment<3>(3) = GlobalRotationParams(rot);
  theta.head<3>() = md - rot * mm;
  return theta;
}

}  // namespace

LabelIkResult FitLabels(const SubjectHand& subject, const LabelFrame& labels,
                        const std::optional<HandPose>& previous, const LabelIkOptions& options) {
  Problem problem{subject, {}, labels.valid, previous, options};
  int valid_points = 0;
  for (int i = 0; i < 6; ++i) {
    if (!labels.valid[i]) continue;
    ++valid_points;
    const double depth = i < 5 ? subject.tip_radius_mm(i) : subject.palm_half_thickness_mm();
    problem.target[i] = InnerPoint(labels.point_mm[i], depth);
  }
  HandPose theta = previous ? *previous : AlignedRestPose(problem);
  if (valid_points > 0) {
    const int iterations = previous ? options.iterations : options.first_frame_iterations;
    double lambda = 1e-3;
    Eigen::MatrixXd jac;
    Eigen::VectorXd r = problem.Residuals(theta, &jac);
    double cost = r.squaredNorm();
    for (int it = 0; it < iterations; ++it) {
      const Eigen::MatrixXd jtj = jac.transpose() * jac;
      const Eigen::VectorXd jtr = jac.transpose() * r;
      Eigen::MatrixXd a = jtj;
      a.diagonal() += lambda * jtj.diagonal() + Eigen::VectorXd::Constant(kNumPoseParams, 1e-6);
      const HandPose step = a.ldlt().solve(-jtr);
      const HandPose candidate = ClampToLimits(theta + step);
      Eigen::MatrixXd cand_jac;
      const Eigen::VectorXd cand_r = problem.Residuals(candidate, &cand_jac);
      const double cand_cost = cand_r.squaredNorm();
      if (cand_cost < cost) {
        const bool converged = cost - cand_cost < 1e-8 * cost;
        theta = candidate, r = cand_r, jac = cand_jac, cost = cand_cost;
        lambda = std::max(lambda / 3, 1e-9);
        if (converged) break;
      } else {
        lambda *= 4;
        if (lambda > 1e8) break;
      }
    }
  }
  LabelIkResult result;
  result.theta = theta;
  result.surface_points = SurfacePoints(subject, ForwardKinematics(subject.skeleton, theta));
  result.valid_points = valid_points;
  double sum = 0;
  for (int i = 0; i < 6; ++i) {
    if (labels.valid[i]) sum += (result.surface_points[i] - labels.point_mm[i]).norm();
  }
  result.mean_residual_mm = valid_points > 0 ? sum / valid_points : 0;
  return result;
}

}  // namespace handtrack::datasets
