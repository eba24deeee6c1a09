#pragma once
// The semi-active device's level table and mechanism record from core/torque's motorised model
// (HIT-SASE, seed 002, SPEC 4.3): the one place where the configuration meets the torque model
// (docs/decisions.md D-CONFIG-9). The model's parameters come from a preset
// (assets/presets/motorised_hit_sase.json, read by torque::findPreset), so the file's constants
// (K, l_0, pitch, gear ratio, encoder counts, level step) have one source.

#include "exo/anthropometry/wearer.hpp"
#include "exo/config/device_config.hpp"
#include "exo/config/level_table.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/pulley_beta.hpp"

namespace exo::config {

/// Name of the default preset of the semi-active device.
inline constexpr const char* kSemiActivePreset = "motorised_hit_sase";

/// The model's set for `wearer` at `beta_rad`: `base` (a MotorisedMechanism set, SI) with beta,
/// tau_low = calcAssistTarget(wearer, target) and level 1. InputError when `base` has the wrong
/// size or beta is outside [-30, 30] deg.
torque::ParamValues motorisedSetFor(const Wearer& wearer, double beta_rad,
                                    const torque::ParamValues& base,
                                    const AssistTarget& target = {});

/// The rail angle beta (rad) whose level-1 PATA is the task angle `task_rad` for this wearer:
/// torque::solveBetaForPata on the motorised mechanism. InputError (field task_deg) naming the
/// reachable range when the task angle is outside it.
torque::BetaSolution calcBetaForTask(const Wearer& wearer, double task_rad,
                                     const torque::ParamValues& base,
                                     const AssistTarget& target = {});

/// The level table of `wearer` at `beta_rad` (torque::calcLevelTable): rows 0 free, 1 low,
/// 2 medium, 3 high; peak torque of each level's curve (N m), nut travel x_n (m), spring
/// extension x_n + l_0 + l_p at the reference angle (m), spindle angle (rad) and motor target in
/// quadrature counts as the model gives them; PATA = the level-1 curve's PATA
/// (torque::calcPata); model = "motorised".
DeviceLevelTable calcMotorisedLevelTable(const Wearer& wearer, double beta_rad,
                                         const torque::ParamValues& base,
                                         const AssistTarget& target = {});

/// The semi-active device's default hard limits with the spring group's safe extension
/// `max_spring_extension_m` = the model's spring travel `travel_max` (D-CONFIG-10).
HardLimits semiActiveLimitsOf(const torque::ParamValues& base);

/// The mechanism constants the file stores, taken from the model: K and l_0 from `base`, level
/// step, pitch, gear ratio and counts per turn from core/torque's drive train.
MechanismRecord mechanismRecordOf(const torque::ParamValues& base);

}  // namespace exo::config
