#pragma once
// What each device part adds to the wearer's load: the load torque with the part less the load
// without it, at 90 deg and at the task angle, with the load case's elbow flexion (the one rule
// of arm_load.hpp, so the words and the curves cannot disagree). Issue 12: the studio, the CLI
// and the fitting report say it as "cuff 0.08 kg: +0.11 N m at 90 deg, +0.10 N m at 120 deg".

#include <string>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"

namespace exo {

struct PartEffect {
  std::string name;
  double mass_kg = 0.0;
  double at_90deg_Nm = 0.0;  ///< added load torque at 90 deg shoulder flexion (N m)
  double at_task_Nm = 0.0;   ///< added load torque at the load case's task angle (N m)
  double task_angle_rad = 0.0;
  double inertia_kgm2 = 0.0;  ///< added arm inertia about the flexion axis (kg m^2)
};

/// One entry per part of `load`, in its order. Validates the load case (InputError).
std::vector<PartEffect> calcPartEffects(const Wearer& wearer, const LoadCase& load);

/// "cuff 0.08 kg: +0.11 N m at 90 deg, +0.10 N m at 120 deg".
std::string describePartEffect(const PartEffect& effect);

}  // namespace exo
