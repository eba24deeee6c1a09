#pragma once
// Design parameters of the exoskeleton's shoulder structure (seed 001, SPEC section 5) and the
// exoskeleton's joint limits. Described once by ParamMeta (romDesignParams(),
// exoJointLimitParams()), which the CLI flags, the studio's ROM panel and the validator use.
// SI inside (rad, m); the metadata shows deg and mm.

#include <vector>

#include "exo/common/param.hpp"
#include "exo/common/units.hpp"

namespace exo::rom {

/// The shoulder structure of the exoskeleton relative to the wearer, SI. Defaults: the design
/// seed 001 chose (phi 15 deg, d_v 80 mm, d_b 10 mm) and our estimates for the rest.
struct RomDesign {
  double phi_rad = degToRad(15.0);  ///< pitch phi of the front-and-rear adjustable linkage (rad)
  double dv_m = 0.080;              ///< d_v: CSE to the horizontal F/E joint along its axis (m)
  double db_m = 0.010;              ///< d_b: CSE behind the CSU, seen from above (m)
  double duser_m = 0.160;           ///< D_user: CSU to the arm sleeve (m)
  double dexo_m = 0.160;            ///< D_exo: CSE to the arm sleeve (m)
  double arm_clearance_m = 0.045;   ///< least distance of the upper-arm axis from the horizontal
                                    ///< joint's centre (m); docs/decisions.md D-ROM-5
  bool operator==(const RomDesign&) const = default;
};

/// Metadata of RomDesign, keys "phi_rad", "dv_m", "db_m", "duser_m", "dexo_m",
/// "arm_clearance_m" (ranges justified in design.cpp).
const std::vector<ParamMeta>& romDesignParams();

/// The fields of `design` in romDesignParams() order (SI).
std::vector<double> toValues(const RomDesign& design);

/// A design from values in romDesignParams() order (SI). Throws InputError when the count is
/// wrong; the values themselves are checked by checkRomDesign.
RomDesign romDesignFromValues(const std::vector<double>& values);

/// Throws InputError naming the field unless every value is finite and within its range and
/// the arm clearance is smaller than the CSU's distance from the horizontal joint (otherwise the
/// arm would collide in every pose).
void checkRomDesign(const RomDesign& design);

/// Joint limits of the exoskeleton's two shoulder joints (rad), in the joint coordinates of
/// SPEC table II (theta_h,exo, theta_s,exo). Not published: our defaults, see design.cpp.
struct ExoJointLimits {
  double h_min_rad = degToRad(-90.0);  ///< horizontal F/E joint, lower stop (rad)
  double h_max_rad = degToRad(90.0);   ///< horizontal F/E joint, upper stop (rad)
  double s_min_rad =
      degToRad(-45.0);  ///< sagittal F/E joint, lower stop (rad), negative = extension
  double s_max_rad = degToRad(170.0);  ///< sagittal F/E joint, upper stop (rad): seed 001's
                                       ///< theta_s,exo maximum, the 170 deg safety limit
  bool operator==(const ExoJointLimits&) const = default;
};

/// Metadata of ExoJointLimits, keys "exo_h_min_rad", "exo_h_max_rad", "exo_s_min_rad",
/// "exo_s_max_rad".
const std::vector<ParamMeta>& exoJointLimitParams();

/// Throws InputError naming the field unless each limit is within its range.
void checkExoJointLimits(const ExoJointLimits& limits);

/// The torque generator's safety limit on the sagittal joint, theta_max = 170 deg (seed 001,
/// SPEC 4.2), reported beside the ROM (rad).
inline constexpr double kSagittalSafetyLimitRad = degToRad(170.0);

}  // namespace exo::rom
