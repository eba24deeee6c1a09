// The configuration's level table is core/torque's motorised model, unchanged
// (docs/decisions.md D-CONFIG-9). The physics is explained once, at the top of
// core/torque/src/motorised.cpp: the moving pulley sits d = r_2 (tan 30 deg + tan beta) along
// the rail, the inner tangent l_p has taken up rope, and the low level's nut travel
// x_n = tau / (r K) - l_0 - l_p puts the peak of the level-1 curve at tau = 0.5 tau_load(90 deg)
// of the wearer; medium and high add 6 mm of nut travel (6 spindle turns, 6 x 333 motor turns);
// free mode parks the nut at the slack limit. This file only renames the rows into the file's
// Level records and adds the spring extension x_n + l_0 + l_p the file stores.

#include "exo/config/motorised_levels.hpp"

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/motorised.hpp"

namespace exo::config {

namespace mp = torque::motorised_param;

namespace {
void requireMotorisedSize(const torque::ParamValues& base) {
  if (base.size() != mp::kCount)
    throw InputError("params", "the motorised model takes " + std::to_string(mp::kCount) +
                                   " parameter values, got " + std::to_string(base.size()));
}
}  // namespace

torque::ParamValues motorisedSetFor(const Wearer& wearer, double beta_rad,
                                    const torque::ParamValues& base, const AssistTarget& target) {
  requireMotorisedSize(base);
  checkParam(torque::MotorisedMechanism().params()[mp::kBeta], beta_rad, "Moving pulley angle",
             "beta_deg");
  torque::ParamValues p = base;
  p[mp::kBeta] = beta_rad;
  p = torque::motorisedSetForWearer(wearer, p, target);
  p[mp::kLevel] = 1.0;
  return p;
}

torque::BetaSolution calcBetaForTask(const Wearer& wearer, double task_rad,
                                     const torque::ParamValues& base, const AssistTarget& target) {
  const torque::MotorisedMechanism mech;
  return torque::solveBetaForPata(mech, motorisedSetFor(wearer, 0.0, base, target), task_rad);
}

DeviceLevelTable calcMotorisedLevelTable(const Wearer& wearer, double beta_rad,
                                         const torque::ParamValues& base,
                                         const AssistTarget& target) {
  requireMotorisedSize(base);
  checkParam(torque::MotorisedMechanism().params()[mp::kBeta], beta_rad, "Moving pulley angle",
             "beta_deg");
  // torque::calcLevelTable owns the tau_low rule (it sets the wearer's level 1); the set it
  // used is `base` at beta with its tau_low and level 1 (the PATA of the file's level 1).
  const torque::MotorisedLevels m = torque::calcLevelTable(wearer, beta_rad, base, target);
  torque::ParamValues p = base;
  p[mp::kBeta] = beta_rad;
  p[mp::kTauLow] = m.target_torque_Nm;
  p[mp::kLevel] = 1.0;
  const torque::MotorisedMechanism mech;
  DeviceLevelTable t;
  t.model = mech.id();
  t.beta_rad = beta_rad;
  t.pata_rad = torque::calcPata(mech, p);
  const char* names[] = {"free", "low", "medium", "high"};
  for (const torque::MotorLevel& row : m.levels) {
    Level l;
    l.level = row.level;
    l.name = names[row.level];
    l.peak_torque_Nm = row.peak_torque_Nm;
    l.nut_travel_m = row.nut_travel_m;
    l.spring_extension_m = row.nut_travel_m + p[mp::kL0] + m.inner_tangent_m;  // eq. 9 at theta_r
    l.spindle_angle_rad = row.spindle_angle_rad;
    l.motor_target_counts = row.encoder_counts;
    t.levels.push_back(l);
  }
  return t;
}

HardLimits semiActiveLimitsOf(const torque::ParamValues& base) {
  requireMotorisedSize(base);
  HardLimits lim;
  lim.max_spring_extension_m = base[mp::kTravel];  // D-CONFIG-10: the model's spring travel
  return lim;
}

MechanismRecord mechanismRecordOf(const torque::ParamValues& base) {
  requireMotorisedSize(base);
  MechanismRecord r;
  r.spring_stiffness_N_per_m = base[mp::kK];
  r.wire_preload_m = base[mp::kL0];
  r.level_step_m = torque::kLevelStep_m;
  r.drive = Drive{};  // core/torque's drive train (level_table.hpp)
  return r;
}

}  // namespace exo::config
