// TEMPORARY: the lead replaces this file by core/torque's motorised model at merge
// (docs/decisions.md D-CONFIG-9). Until then `exostudio-cli export` computes the level
// table with the closed-form relations of SPEC 4.3:
//
// The moving pulley sits d = r_2 (tan 30 deg + tan beta) along the rail; the wire between
// pulleys 2 and 3 (radius R each) then has the tangent length l_p = sqrt(d_c^2 - (2R)^2) with
// d_c = d + 2R. The spring group (stiffness K, preload l_0) is stretched by x_n + l_0 + l_p when
// the nut is at x_n, and pulls with F_s = K (x_n + l_0 + l_p) = tau / r, r being the force arm at
// the PATA. So the low level (tau_1 = 0.5 tau_load(90 deg)) needs
//     x_1 = tau_1 / (r K) - l_0 - l_p,    theta_s = 2 pi x_n / p
// (SPEC's corrected units), and each further level adds 6 mm of nut travel = 6 spindle turns =
// 6 * 333 motor turns, hence tau_k = r K (x_1 + l_0 + l_p + (k - 1) 6 mm). Free mode parks the
// nut `wire_slack_m` past the point where the wire goes slack (x_n = -l_0 - l_p), so the spring
// is not stretched and the device gives no torque.

#include "exo/config/level_table_spec43.hpp"

#include <cmath>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"

namespace exo::config {

double calcPataForBetaSpec43(const Spec43Params& p, double beta_rad) {
  return p.pata_at_zero_beta_rad - beta_rad;
}

double calcBetaForPataSpec43(const Spec43Params& p, double pata_rad) {
  return p.pata_at_zero_beta_rad - pata_rad;
}

LevelTable calcLevelTableSpec43(const Spec43Params& p, double low_torque_Nm, double beta_rad) {
  requireInRange("Rail angle", "beta_deg", radToDeg(beta_rad), -30.0, 30.0, "deg");
  requirePositive("Low-level torque", "low_torque_Nm", low_torque_Nm, "N m");
  requirePositive("Spring stiffness", "spring_stiffness_N_per_m", p.spring_stiffness_N_per_m, "N/m");
  requirePositive("Force arm", "force_arm_m", p.force_arm_m, "m");
  requirePositive("Rail distance", "rail_distance_m", p.rail_distance_m, "m");
  requirePositive("Pulley radius", "pulley_radius_m", p.pulley_radius_m, "m");
  requirePositive("Screw pitch", "screw_pitch_m", p.drive.screw_pitch_m, "m");
  requirePositive("Gear ratio", "gear_ratio", p.drive.gear_ratio, "");

  const double two_r = 2.0 * p.pulley_radius_m;
  const double d = p.rail_distance_m * (std::tan(degToRad(30.0)) + std::tan(beta_rad));
  const double dc = d + two_r;
  const double lp = std::sqrt(std::max(0.0, dc * dc - two_r * two_r));  // d >= 0 for beta >= -30
  const double rk = p.force_arm_m * p.spring_stiffness_N_per_m;         // N m per m of extension

  LevelTable t;
  t.model = "spec43_closed_form";
  t.beta_rad = beta_rad;
  t.pata_rad = calcPataForBetaSpec43(p, beta_rad);

  Level free;
  free.level = 0;
  free.name = "free";
  free.nut_travel_m = -p.wire_preload_m - lp - p.wire_slack_m;
  free.spring_extension_m = -p.wire_slack_m;
  free.peak_torque_Nm = 0.0;
  free.spindle_angle_rad = spindleAngleFromNutTravel(p.drive, free.nut_travel_m);
  free.motor_target_counts = motorCountsFromSpindleAngle(p.drive, free.spindle_angle_rad);
  t.levels.push_back(free);

  const double ext1 = low_torque_Nm / rk;
  const Level low{1, "low", low_torque_Nm, ext1 - p.wire_preload_m - lp, ext1,
                  spindleAngleFromNutTravel(p.drive, ext1 - p.wire_preload_m - lp), 0};
  const char* names[] = {"low", "medium", "high"};
  for (int k = 1; k <= 3; ++k) {
    const double step = (k - 1) * p.level_step_m;
    Level lv = low;
    lv.level = k;
    lv.name = names[k - 1];
    lv.nut_travel_m = low.nut_travel_m + step;
    lv.spring_extension_m = ext1 + step;
    lv.peak_torque_Nm = rk * lv.spring_extension_m;
    // Add the step as whole spindle turns so that levels differ by exact encoder counts.
    const double step_turns = step / p.drive.screw_pitch_m;
    lv.spindle_angle_rad = low.spindle_angle_rad + 2.0 * kPi * step_turns;
    lv.motor_target_counts = motorCountsFromSpindleAngle(p.drive, low.spindle_angle_rad) +
                             std::llround(step_turns * static_cast<double>(countsPerSpindleTurn(p.drive)));
    t.levels.push_back(lv);
  }
  t.levels[1].peak_torque_Nm = low_torque_Nm;  // exactly the target, not r K (tau / (r K))
  return t;
}

LevelTable calcLevelTableSpec43(const Spec43Params& p, const Wearer& wearer, double beta_rad) {
  return calcLevelTableSpec43(p, calcTargetTorque(wearer), beta_rad);
}

}  // namespace exo::config
