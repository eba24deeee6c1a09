// Seed 001's pipeline (Simulation I) runs exoskeleton -> wearer: FK of the exoskeleton gives the
// sleeve, the wearer's IK gives the wearer's angles, and "the angles of the user cannot be
// greater than that of the exoskeleton". We run the same coupling the other way round, from a
// wearer pose to the exoskeleton pose that carries the same sleeve point, so the ROM comes out
// on a regular grid of wearer angles (docs/decisions.md D-ROM-4). Both directions agree:
// tests/rom/test_coupling.cpp runs the paper's direction and comes back.

#include "exo/rom/coupling.hpp"

#include <cmath>

#include "rom_kernel.hpp"

namespace exo::rom {

std::string toString(RomCell cell) {
  switch (cell) {
    case RomCell::Free:
      return "free";
    case RomCell::ExoHorizontalLimit:
      return "exo_horizontal_limit";
    case RomCell::ExoSagittalLimit:
      return "exo_sagittal_limit";
    case RomCell::ArmHitsJoint:
      return "arm_hits_joint";
  }
  return "unknown";
}

PoseCheck checkWearerPose(const RomDesign& design, const ExoJointLimits& limits,
                          ShoulderAngles wearer) {
  const detail::RomKernel k(design, limits);
  const double ss = std::sin(wearer.s_rad);
  return k.eval(-ss * std::sin(wearer.h_rad), ss * std::cos(wearer.h_rad), std::cos(wearer.s_rad));
}

}  // namespace exo::rom
