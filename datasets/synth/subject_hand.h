// The synthetic benchmark's subjects: a solid hand surface that is NOT a sum of Gaussians,
// built from a few hand measurements, posed by the subject's own kinematics
// (subject_pose.h).
//
// Each phalanx (and the thumb's metacarpal) is a tapered capsule (the convex hull of two
// spheres), the palm a rounded box, the forearm a long tapered capsule rigidly attached to
// the palm that leaves the image. Everything is in the wrist frame of subject_pose.h (x
// distal, y radial, z dorsal; mm).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <nlohmann/json.hpp>

#include "datasets/synth/subject_pose.h"

namespace handtrack::datasets {

// What varies between subjects.
struct SubjectMeasurements {
  double hand_length_mm = 0;  // wrist joint to the tip of the middle finger
  double palm_length_mm = 0;  // wrist joint to the middle finger's MCP joint
  double palm_width_mm = 0;   // across the four MCP joints, soft tissue included
  // Length of each digit (thumb: from its CMC joint) over the middle finger's (MCP to tip).
  std::array<double, kDigits> digit_length_ratio{};
  double finger_thickness_mm = 0;  // diameter of the middle finger's proximal phalanx
  Eigen::Vector3d thumb_cmc_in_wrist_mm = Eigen::Vector3d::Zero();  // thumb placement
  double thumb_rest_abduction_rad = 0;  // rest angle of the thumb's metacarpal from the palm's axis

  nlohmann::json ToJson() const;
};

// Subject k: k = 0 is the default subject of synthdexter (proportions close to those of the
// Dexter 1 actor, so that the actor's labelled poses can be fitted); k >= 1 draws from a
// seeded distribution of adult hands: hand length within about +-12% of the population
// mean (coefficient of variation about 5%, as in US Army hand anthropometry: Greiner,
// "Hand Anthropometry of U.S. Army Personnel", Natick TR-92/011, 1991), palm width, the
// digits' length ratios, finger thickness and thumb placement. The same k gives the same
// subject on every platform.
SubjectMeasurements SubjectMeasurementsOf(int k);

struct SubjectHand {
  SubjectMeasurements measurements;
  struct Digit {
    Eigen::Vector3d base_in_wrist_mm;         // base joint centre (thumb: CMC)
    Eigen::Quaterniond wrist_from_rest_base;  // rest frame of the base segment
    std::array<double, kSegments>
        length_mm;  // joint to joint; the last ends at the end-sphere centre
    std::array<double, kSegments + 1> radius_mm;  // capsule radii at the joints and the end
  };
  std::array<Digit, kDigits> digits;
  Eigen::Vector3d palm_box_centre_in_wrist_mm;
  Eigen::Vector3d palm_box_half_extent_mm;  // of the inner box; the rounding adds to it
  double palm_box_rounding_mm = 0;
  Eigen::Vector3d palm_landmark_in_wrist_mm;  // the labelled palm centre, mid-palm
  Eigen::Vector3d forearm_near_in_wrist_mm, forearm_far_in_wrist_mm;
  double forearm_near_radius_mm = 0, forearm_far_radius_mm = 0;
};

SubjectHand MakeSubject(const SubjectMeasurements& m);

// The posed subject: every segment's frame and the landmarks, camera frame.
struct PosedSubject {
  std::array<std::array<Eigen::Isometry3d, kSegments>, kDigits> camera_from_segment;
  Eigen::Isometry3d camera_from_wrist;
  // Centre of each digit's end sphere and the palm landmark: the points the labels mark.
  std::array<Eigen::Vector3d, kDigits + 1> landmark_in_camera;
};

PosedSubject PoseSubjectHand(const SubjectHand& subject, const SubjectPose& pose);

}  // namespace handtrack::datasets
