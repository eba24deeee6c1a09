#pragma once
// Forward and inverse kinematics of the wearer's and the exoskeleton's shoulders (seed 001,
// tables I and II; SPEC section 5). Frame 0 (both chains' base frame) has its origin at the
// wearer's shoulder centre CSU, z0 pointing down along the hanging arm, y0 forward, x0 = y0 x z0
// (towards the body's midline for the right shoulder). Positions in m, angles in rad.
// theta_s = 0 is the arm hanging, pi/2 forward and horizontal (SPEC 2); theta_h = 0 is the
// sagittal plane, positive outward (horizontal extension for the right arm).

#include <Eigen/Core>
#include <array>

#include "exo/rom/design.hpp"
#include "exo/rom/dh.hpp"

namespace exo::rom {

/// The two angles of a 2 DoF shoulder (rad): horizontal F/E theta_h and sagittal F/E theta_s.
struct ShoulderAngles {
  double h_rad = 0.0;
  double s_rad = 0.0;
};

/// SPEC table I: rows 1', 2' and the sleeve for sleeve distance D_user (m).
std::array<DhRow, 3> wearerDhRows(double duser_m, ShoulderAngles wearer);

/// Which sign the pitch phi takes in alpha_1 of table II (docs/decisions.md D-ROM-2).
enum class PitchSign {
  Consistent,    ///< alpha_1 = -pi/2 - phi: joint 5's -phi offset cancels the axis tilt (default)
  PaperLiteral,  ///< alpha_1 = -pi/2 + phi as printed
};

/// SPEC table II with the typo fixed (joint 3 uses theta_h,exo): rows 1-5 and the sleeve.
std::array<DhRow, 6> exoDhRows(const RomDesign& design, ShoulderAngles exo,
                               PitchSign sign = PitchSign::Consistent);

/// Sleeve position p_0S of the wearer in frame 0 (m), closed form of table I.
Eigen::Vector3d calcWearerSleeve(double duser_m, ShoulderAngles wearer);

/// Wearer's inverse kinematics: the angles whose arm axis points at p_0S. Uses the direction
/// only (the sleeve slides along the arm, D-ROM-3): theta_s in [0, pi], theta_h in (-pi, pi];
/// theta_h = 0 on the vertical (theta_s = 0 or pi). p_0S must not be the origin.
ShoulderAngles solveWearerIk(const Eigen::Vector3d& p_0S);

/// The exoskeleton's shoulder centre CSE in frame 0 (m): d_b behind the CSU.
Eigen::Vector3d getCse(const RomDesign& design);

/// Unit axis of the horizontal F/E joint (joint 3) in frame 0, pointing up.
Eigen::Vector3d calcHorizontalAxisUp(const RomDesign& design);

/// Centre of the horizontal F/E joint in frame 0 (m): d_v above the CSE on its axis (D-ROM-5).
Eigen::Vector3d calcHorizontalJointCentre(const RomDesign& design);

/// Exoskeleton sleeve position p_0S in frame 0 (m), closed form of table II (Consistent sign).
Eigen::Vector3d calcExoSleeve(const RomDesign& design, ShoulderAngles exo);

/// Exoskeleton's inverse kinematics (Consistent sign): the joint angles whose sleeve direction
/// from the CSE points at p_0S, on the branch theta_h,exo in [-pi/2, pi/2] (theta_s,exo then in
/// [-pi + phi, pi + phi]). The other branch is (theta_h -/+ pi, 2 phi - theta_s).
ShoulderAngles solveExoIk(const RomDesign& design, const Eigen::Vector3d& p_0S);

/// The wearer's sagittal elevation of a point in the sagittal plane (x0 = 0): the wearer's IK
/// written as one signed angle, atan2(y, z) in [-pi/2, 3pi/2): negative = extension,
/// beyond pi = past the vertical towards the back.
double sagittalElevation(const Eigen::Vector3d& p_0S);

}  // namespace exo::rom
