// The benchmark subject's own kinematics. Written for the synthetic benchmark and sharing
// nothing with the tracker's skeleton or pose (tracker/hand_skeleton.h, hand_pose.h): its
// own frames, joint parametrisation, joint limits and degrees of freedom, so that the
// ground truth is not restricted to what the tracker can represent.
//
// Wrist frame (the root) of a right hand: origin at the wrist joint centre, x distal
// (towards the middle finger), y radial (towards the thumb), z dorsal (out of the back of
// the hand). The camera frame is OpenCV's (tracker/depth_image.h).
//
// Digits d = 0 thumb, 1 index, 2 middle, 3 ring, 4 little; each a chain of three segments
// k = 0 (metacarpal of the thumb / proximal phalanx), 1, 2 (distal). A segment's frame has
// its origin at its proximal joint and x along the segment; at rest, y is the joint's
// flexion axis and z its abduction axis. Each joint's rotation is a rotation vector in the
// segment's rest frame, R = exp(flexion * y + abduction * z + twist * x): a joint is one
// exponential map, not a sequence of Euler angles. Positive flexion curls towards the palm
// (x towards -z); positive abduction turns towards the thumb side (x towards +y).
//
// Degrees of freedom (21 joint components plus the global 6): fingers' base joints
// (MCP) flexion and abduction, their middle (PIP) and end (DIP) joints flexion; the
// thumb's base joint (CMC) flexion, abduction and axial twist (opposition), its MCP and IP
// flexion.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace handtrack::datasets {

inline constexpr int kDigits = 5;
inline constexpr int kSegments = 3;
enum JointAxis : int { kTwist = 0, kFlexion = 1, kAbduction = 2 };  // rotation-vector index

struct SubjectPose {
  Eigen::Vector3d wrist_in_camera_mm = Eigen::Vector3d::Zero();
  Eigen::Quaterniond camera_from_wrist = Eigen::Quaterniond::Identity();
  // joint_rotvec[d][k]: rotation vector (twist, flexion, abduction) of segment k of digit d
  // relative to its rest frame, rad. Only the components listed by SubjectDofs() move.
  std::array<std::array<Eigen::Vector3d, kSegments>, kDigits> joint_rotvec;

  SubjectPose();
};

// One moving joint component and its limits.
struct SubjectDof {
  int digit, segment;
  JointAxis axis;
  double lo_rad, hi_rad;
  const char* name;
};
inline constexpr int kNumSubjectDofs = 21;

// The 21 joint components and their limits: active ranges of motion of the adult hand as
// the American Academy of Orthopaedic Surgeons records them (Greene & Heckman, "The
// Clinical Measurement of Joint Motion", AAOS 1994): finger MCP flexion 90 deg and
// hyperextension 45, PIP flexion 100, DIP flexion 90 and hyperextension 10; thumb CMC
// palmar abduction 70, CMC flexion 15 and extension 20, MCP flexion 50, IP flexion 80 and
// hyperextension 20 (the thumb's components are measured from the subject's resting thumb,
// which is already abducted: its CMC abduction spans AAOS's 70 deg from 10 deg of
// adduction). Finger abduction at the MCP, which AAOS does not tabulate: about 20 to 30 deg
// each way (Kapandji, The Physiology of the Joints, vol. 1). Thumb opposition
// (CMC twist): 0 to 45 deg of pronation. Used only to keep fits of labels plausible.
const std::array<SubjectDof, kNumSubjectDofs>& SubjectDofs();

double& DofValue(SubjectPose& pose, const SubjectDof& dof);
double DofValue(const SubjectPose& pose, const SubjectDof& dof);

// A pose moved by a tangent vector: translation += delta[0..2] (mm), rotation
// exp(delta[3..5]) * camera_from_wrist (camera-frame rotation vector, rad), joint
// component i += delta[6 + i] (SubjectDofs order). No limits are applied.
inline constexpr int kSubjectTangentDim = 6 + kNumSubjectDofs;
using SubjectTangent = Eigen::Matrix<double, kSubjectTangentDim, 1>;
SubjectPose Retract(const SubjectPose& pose, const SubjectTangent& delta);

// Each joint component clamped to its limits.
SubjectPose ClampToSubjectLimits(SubjectPose pose);

// camera_from_wrist of the hand at rest in front of the camera: palm towards it, fingers
// up in the image (wrist x = camera -y), thumb on the image's right (wrist y = camera x).
Eigen::Matrix3d PalmTowardsCamera();

// Rotation of a rotation vector (Rodrigues).
Eigen::Matrix3d RotationFromVector(const Eigen::Vector3d& rotvec);

}  // namespace handtrack::datasets
