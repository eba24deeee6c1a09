// Torque-side limits: the zero-torque runs of a torque curve over theta_s,exo and the safety
// limit, both mapped to the wearer's elevation through seed 001's own pipeline (exoskeleton FK,
// wearer IK) in the sagittal plane.

#include "exo/rom/torque_limits.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/rom/kinematics.hpp"

namespace exo::rom {

double calcWearerElevationAtExo(const RomDesign& design, double exo_s_rad) {
  // docs/decisions.md D-ROM-12: the paper's direction, exoskeleton FK then wearer IK.
  return sagittalElevation(calcExoSleeve(design, {0.0, exo_s_rad}));
}

ZeroTorqueZone calcZoneAtWearer(const RomDesign& design, double exo_from_rad, double exo_to_rad,
                                const std::string& kind) {
  return {exo_from_rad, exo_to_rad, calcWearerElevationAtExo(design, exo_from_rad),
          calcWearerElevationAtExo(design, exo_to_rad), kind};
}

std::vector<ZeroTorqueZone> findZeroTorqueZones(const RomDesign& design,
                                                std::span<const double> theta_rad,
                                                std::span<const double> torque_Nm, double tol_Nm) {
  if (theta_rad.size() != torque_Nm.size() || theta_rad.empty())
    throw InputError("torque_Nm", "torque curve is not accepted: expected as many torque values (" +
                                      std::to_string(torque_Nm.size()) + ") as angles (" +
                                      std::to_string(theta_rad.size()) + "), at least one");
  requireInRange("Zero-torque tolerance", "tol_Nm", tol_Nm, 0.0, kZeroTolMax_Nm, "N m");
  for (std::size_t i = 0; i < theta_rad.size(); ++i) {
    if (!std::isfinite(theta_rad[i]) || (i > 0 && !(theta_rad[i] > theta_rad[i - 1])))
      throw InputError("theta_rad", "torque curve angle " + std::to_string(i) + " = " +
                                        formatNumber(theta_rad[i]) +
                                        " rad is not accepted: expected finite, strictly "
                                        "increasing angles");
    if (!std::isfinite(torque_Nm[i]))
      throw InputError("torque_Nm", "torque curve value " + std::to_string(i) + " = " +
                                        formatNumber(torque_Nm[i]) +
                                        " N m is not accepted: expected a finite value");
  }
  std::vector<ZeroTorqueZone> zones;
  std::size_t i = 0;
  while (i < theta_rad.size()) {
    if (std::abs(torque_Nm[i]) > tol_Nm) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < theta_rad.size() && std::abs(torque_Nm[j + 1]) <= tol_Nm) ++j;
    zones.push_back({theta_rad[i], theta_rad[j], calcWearerElevationAtExo(design, theta_rad[i]),
                     calcWearerElevationAtExo(design, theta_rad[j])});
    i = j + 1;
  }
  return zones;
}

SafetyCheck calcSafetyCheck(const RomDesign& design, const RomRanges& ranges,
                            double exo_limit_rad) {
  SafetyCheck s;
  s.exo_limit_rad = exo_limit_rad;
  s.wearer_limit_rad = calcWearerElevationAtExo(design, exo_limit_rad);
  s.sagittal_max_within_rad = std::min(ranges.sagittal_max.angle_rad, s.wearer_limit_rad);
  s.limits_rom = ranges.valid && s.wearer_limit_rad < ranges.sagittal_max.angle_rad;
  return s;
}

}  // namespace exo::rom
