#pragma once
// Torque-side limits shown on the ROM result: where the torque generator's curve is zero (the
// wearer can move there but gets no assistance) and the 170 deg safety limit of the sagittal
// joint (seed 001, SPEC 4.2). The torque curve comes in as plain vectors over the exoskeleton's
// sagittal joint angle theta_s,exo, so core/rom does not depend on core/torque. Angles in rad,
// torque in N m.

#include <span>
#include <string>
#include <vector>

#include "exo/rom/design.hpp"
#include "exo/rom/ranges.hpp"

namespace exo::rom {

/// The wearer's sagittal elevation when the exoskeleton is at theta_s,exo in the sagittal
/// plane (theta_h,exo = 0): seed 001's pipeline as written, exoskeleton FK then wearer IK (rad).
double calcWearerElevationAtExo(const RomDesign& design, double exo_s_rad);

/// The largest zero-torque tolerance findZeroTorqueZones accepts (N m).
inline constexpr double kZeroTolMax_Nm = 1e3;

/// A run of consecutive samples with |torque| <= tolerance.
struct ZeroTorqueZone {
  double exo_from_rad = 0.0;     ///< first sample's theta_s,exo (rad)
  double exo_to_rad = 0.0;       ///< last sample's theta_s,exo (rad)
  double wearer_from_rad = 0.0;  ///< the wearer's elevation there (rad)
  double wearer_to_rad = 0.0;
  std::string kind = "zero";  ///< "zero", or "negative" (the generator pulls the arm down)
};

/// The interval [exo_from, exo_to] of theta_s,exo (rad) seen from the wearer. The studio maps
/// the torque model's no-assist zones (torque::isNoAssistZone: zero and negative) with it, so
/// the ROM view shows the one zone classification of core/torque.
ZeroTorqueZone calcZoneAtWearer(const RomDesign& design, double exo_from_rad, double exo_to_rad,
                                const std::string& kind = "zero");

/// Zero-torque zones of the curve (theta_rad strictly increasing, same length as torque_Nm,
/// every value finite; InputError "theta_rad"/"torque_Nm" otherwise). tol_Nm >= 0.
std::vector<ZeroTorqueZone> findZeroTorqueZones(const RomDesign& design,
                                                std::span<const double> theta_rad,
                                                std::span<const double> torque_Nm, double tol_Nm);

/// The safety limit seen from the wearer.
struct SafetyCheck {
  double exo_limit_rad = kSagittalSafetyLimitRad;  ///< theta_s,exo limit (rad)
  double wearer_limit_rad = 0.0;         ///< wearer's elevation with the exoskeleton at the limit
  double sagittal_max_within_rad = 0.0;  ///< min(simulated sagittal max, wearer_limit) (rad)
  bool limits_rom = false;               ///< the safety limit is below the simulated maximum
};

/// Safety limit against the simulated ranges.
SafetyCheck calcSafetyCheck(const RomDesign& design, const RomRanges& ranges,
                            double exo_limit_rad = kSagittalSafetyLimitRad);

}  // namespace exo::rom
