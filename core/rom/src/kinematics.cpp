// Kinematics of the two shoulders (seed 001, section II-B; SPEC section 5).
//
// Both chains start in frame 0 at the wearer's shoulder centre (CSU): z0 down the hanging arm,
// y0 forward, x0 = y0 x z0. Table I (wearer) multiplies out to the sleeve at
//     p_0S = D_user * (-sin th_s sin th_h, sin th_s cos th_h, cos th_s),
// a spherical pair: theta_s is the elevation from hanging, theta_h the plane of elevation
// (rotation about the vertical). Its inverse is closed form (atan2 of the components).
//
// Table II (exoskeleton): row 1 turns frame 0 by +pi/2 about x0 and moves d_b along the new z,
// which is -y0: the exoskeleton's shoulder centre (CSE) sits d_b behind the CSU, as the paper
// says ("increasing d_b shifts CSE posteriorly"). Row 2 turns by -pi/2 -/+ phi about x and moves
// d_v up the horizontal F/E axis (joint 3); row 4 moves -d_v back down the same axis, and since
// joint 3 is a pure rotation about that axis the two d_v cancel: the sleeve does not depend on
// d_v (pinned by a test). With R_02 = RotX(-phi) (the Consistent sign, D-ROM-2) the sleeve is
//     p_0S = CSE + D_exo * RotX(-phi) (-sin psi sin th_h, sin psi cos th_h, cos psi),
//     psi = theta_s,exo - phi,
// so in the sagittal plane (theta_h,exo = 0) theta_s,exo is the sleeve's elevation seen from
// the CSE: joint 5's -phi offset undoes the axis tilt. The exoskeleton's inverse kinematics
// undoes RotX(-phi) and reads the same spherical pair.

#include "exo/rom/kinematics.hpp"

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"

namespace exo::rom {
namespace {

// Spherical pair of a direction v in the frame where the chain's pair is written.
ShoulderAngles sphericalPair(double x, double y, double z) {
  const double rho = std::sqrt(x * x + y * y);
  ShoulderAngles a;
  a.s_rad = std::atan2(rho, z);
  // On the vertical the plane of elevation is undefined; 0 keeps FK(IK(p)) = p.
  a.h_rad = rho > 1e-15 * std::abs(z) ? std::atan2(-x, y) : 0.0;
  return a;
}

double pitchSignFactor(PitchSign sign) {
  return sign == PitchSign::Consistent ? -1.0 : 1.0;
}

}  // namespace

std::array<DhRow, 3> wearerDhRows(double duser_m, ShoulderAngles w) {
  return {{{0.0, 0.0, 0.0, kPi / 2 + w.h_rad},
           {-kPi / 2, 0.0, 0.0, -kPi / 2 + w.s_rad},
           {0.0, duser_m, 0.0, 0.0}}};
}

std::array<DhRow, 6> exoDhRows(const RomDesign& d, ShoulderAngles e, PitchSign sign) {
  // docs/decisions.md D-ROM-2: the sign of phi in alpha_1; D-ROM-1: joint 3 uses th_h,exo.
  const double alpha1 = -kPi / 2 + pitchSignFactor(sign) * d.phi_rad;
  return {{{kPi / 2, 0.0, d.db_m, 0.0},
           {alpha1, 0.0, d.dv_m, 0.0},
           {0.0, 0.0, 0.0, kPi / 2 + e.h_rad},
           {0.0, 0.0, -d.dv_m, 0.0},
           {-kPi / 2, 0.0, 0.0, -d.phi_rad - kPi / 2 + e.s_rad},
           {0.0, d.dexo_m, 0.0, 0.0}}};
}

Eigen::Vector3d calcWearerSleeve(double duser_m, ShoulderAngles w) {
  const double ss = std::sin(w.s_rad), cs = std::cos(w.s_rad);
  return duser_m * Eigen::Vector3d(-ss * std::sin(w.h_rad), ss * std::cos(w.h_rad), cs);
}

ShoulderAngles solveWearerIk(const Eigen::Vector3d& p) {
  // docs/decisions.md D-ROM-3: the direction only; the sleeve slides along the arm.
  if (!(p.norm() > 0.0) || !p.allFinite())
    throw InputError("sleeve_position_m",
                     "sleeve position is not accepted: expected a finite point away from the "
                     "wearer's shoulder centre");
  return sphericalPair(p.x(), p.y(), p.z());
}

Eigen::Vector3d getCse(const RomDesign& d) {
  return {0.0, -d.db_m, 0.0};
}

Eigen::Vector3d calcHorizontalAxisUp(const RomDesign& d) {
  // z_2 = RotX(-phi) z_0 points down and forward; the joint sits on its upper side.
  return {0.0, -std::sin(d.phi_rad), -std::cos(d.phi_rad)};
}

Eigen::Vector3d calcHorizontalJointCentre(const RomDesign& d) {
  // docs/decisions.md D-ROM-5: above the shoulder, where the paper's Fig. 3 draws it.
  return getCse(d) + d.dv_m * calcHorizontalAxisUp(d);
}

Eigen::Vector3d calcExoSleeve(const RomDesign& d, ShoulderAngles e) {
  const double psi = e.s_rad - d.phi_rad;
  const double sp = std::sin(psi), cp = std::cos(psi);
  const Eigen::Vector3d w(-sp * std::sin(e.h_rad), sp * std::cos(e.h_rad), cp);
  // RotX(-phi) applied to w.
  const double c = std::cos(d.phi_rad), s = std::sin(d.phi_rad);
  return getCse(d) +
         d.dexo_m * Eigen::Vector3d(w.x(), c * w.y() + s * w.z(), -s * w.y() + c * w.z());
}

ShoulderAngles solveExoIk(const RomDesign& d, const Eigen::Vector3d& p) {
  const Eigen::Vector3d v = p - getCse(d);
  if (!(v.norm() > 0.0) || !v.allFinite())
    throw InputError("sleeve_position_m",
                     "sleeve position is not accepted: expected a finite point away from the "
                     "exoskeleton's shoulder centre");
  // Undo RotX(-phi): v' = RotX(phi) v.
  const double c = std::cos(d.phi_rad), s = std::sin(d.phi_rad);
  ShoulderAngles a = sphericalPair(v.x(), c * v.y() - s * v.z(), s * v.y() + c * v.z());
  double psi = a.s_rad;
  if (a.h_rad > kPi / 2) {
    a.h_rad -= kPi;
    psi = -psi;
  } else if (a.h_rad < -kPi / 2) {
    a.h_rad += kPi;
    psi = -psi;
  }
  a.s_rad = psi + d.phi_rad;
  return a;
}

double sagittalElevation(const Eigen::Vector3d& p) {
  double e = std::atan2(p.y(), p.z());
  if (e < -kPi / 2) e += 2 * kPi;
  return e;
}

}  // namespace exo::rom
