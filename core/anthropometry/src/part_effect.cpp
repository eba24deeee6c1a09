#include "exo/anthropometry/part_effect.hpp"

#include <cmath>

#include "exo/common/format.hpp"
#include "exo/common/units.hpp"

namespace exo {

std::vector<PartEffect> calcPartEffects(const Wearer& wearer, const LoadCase& load) {
  checkLoadCase(wearer, load);
  LoadCase without = load;
  without.device_masses.clear();
  const LoadMoments base = calcLoadMoments(wearer, without);
  const double base_inertia = calcArmInertia(wearer, without);
  std::vector<PartEffect> out;
  for (const DevicePart& part : load.device_masses) {
    LoadCase one = without;
    one.device_masses = {part};
    const LoadMoments m = calcLoadMoments(wearer, one);
    PartEffect e;
    e.name = part.name;
    e.mass_kg = part.mass_kg;
    e.task_angle_rad = load.task_angle_rad;
    e.at_90deg_Nm = calcLoadTorque(m, kPi / 2.0) - calcLoadTorque(base, kPi / 2.0);
    e.at_task_Nm =
        calcLoadTorque(m, load.task_angle_rad) - calcLoadTorque(base, load.task_angle_rad);
    e.inertia_kgm2 = calcArmInertia(wearer, one) - base_inertia;
    out.push_back(e);
  }
  return out;
}

namespace {
std::string signedNm(double v) {
  return (v >= 0.0 ? "+" : "") + formatFixed(v, 2) + " N m";
}
}  // namespace

std::string describePartEffect(const PartEffect& e) {
  std::string text =
      e.name + " " + formatNumber(e.mass_kg, 2) + " kg: " + signedNm(e.at_90deg_Nm) + " at 90 deg";
  const double task_deg = radToDeg(e.task_angle_rad);
  if (std::fabs(task_deg - 90.0) > 0.5)
    text += ", " + signedNm(e.at_task_Nm) + " at " + formatFixed(task_deg, 0) + " deg";
  return text;
}

}  // namespace exo
