#pragma once
// One wearer pose checked against the exoskeleton: which exoskeleton pose follows it, and
// whether that pose is allowed (seed 001's collision rule, docs/decisions.md D-ROM-4/5).

#include <cstdint>
#include <string>

#include "exo/rom/design.hpp"
#include "exo/rom/kinematics.hpp"

namespace exo::rom {

/// Outcome for one wearer pose.
enum class RomCell : std::uint8_t {
  Free = 0,                ///< the exoskeleton follows within its joint limits, arm clear
  ExoHorizontalLimit = 1,  ///< the needed theta_h,exo is outside the horizontal joint's stops
  ExoSagittalLimit = 2,    ///< the needed theta_s,exo is outside the sagittal joint's stops
  ArmHitsJoint = 3,  ///< the upper arm comes closer than the clearance to the horizontal joint
};

/// Machine name: "free", "exo_horizontal_limit", "exo_sagittal_limit", "arm_hits_joint".
std::string toString(RomCell cell);

/// The exoskeleton pose that follows a wearer pose and the outcome.
struct PoseCheck {
  RomCell cell = RomCell::Free;
  ShoulderAngles exo;            ///< joint angles (rad); the branch within limits when there is one
  double sleeve_distance_m = 0;  ///< CSU to the common sleeve point along the arm (m)
  double slip_m = 0;             ///< sleeve_distance - D_user: sleeve slide along the arm (m)
};

/// Checks one wearer pose. The exoskeleton's sleeve is put on the wearer's upper-arm axis (the
/// point of the axis at D_exo from the CSE, closed form) and its joint angles found by the
/// exoskeleton's inverse kinematics; the pose collides when those angles leave the joint limits
/// or the arm passes the horizontal joint closer than the clearance. `design` and `limits` must
/// have passed checkRomDesign / checkExoJointLimits.
PoseCheck checkWearerPose(const RomDesign& design, const ExoJointLimits& limits,
                          ShoulderAngles wearer);

}  // namespace exo::rom
