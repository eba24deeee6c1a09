#pragma once
// Building a configuration from what the fitter enters (the export's model side). The level
// table comes in as a DeviceLevelTable value from whichever torque model computed it.

#include <optional>
#include <string>

#include "exo/anthropometry/wearer.hpp"
#include "exo/config/device_config.hpp"
#include "exo/config/level_table.hpp"
#include "exo/torque/preset.hpp"

namespace exo::config {

/// Inputs of the semi-active device's file. SI units.
struct SemiActiveInputs {
  WearerSpec wearer;
  std::optional<double> task_angle_rad;  ///< recorded in pata when the PATA was chosen for a task
  AssistTarget target;    ///< what level 1 follows (with the tool: recorded in the wearer record)
  DeviceIdentity device;  ///< kind is forced to SemiActive
  MechanismRecord mechanism;
  ControllerGains controller;
  HardLimits limits;
};

/// The configuration for `in` with the level table `table` (levels[0] free mode, then 1..3).
/// Throws InputError for a bad wearer or a table without levels 0..3. Does not validate
/// against limits (validateConfig does); reals are canonicalized.
DeviceConfig makeSemiActiveConfig(const SemiActiveInputs& in, const DeviceLevelTable& table,
                                  const std::string& studio_version);

/// Inputs of a passive device's settings sheet.
struct PassiveInputs {
  WearerSpec wearer;
  DeviceIdentity device;  ///< kind PassivePulley or PassiveSpringCam
  PassiveSettings settings;
  HardLimits limits;
};

/// Name of the default preset of a passive kind: "pulley_hit_pose" or "spring_cam".
/// InputError for the semi-active kind.
std::string passivePresetName(DeviceKind kind);

/// The settings sheet of a passive kind from its mechanism preset (D-CONFIG-7): the pulley
/// device takes K, L_i (pretension), alpha (hole) and beta (slot) of a "pulley" preset; the
/// spring-cam device takes k and alpha_0 (hinge start angle) of a "spring_cam" preset, with no
/// pretension. The spring part names the stiffness. InputError when the preset's mechanism does
/// not fit the kind, or alpha / beta fall between holes / slots.
PassiveInputs passiveInputsFromPreset(DeviceKind kind, const torque::Preset& preset);

/// Pulley device: hole number of an arm-pulley angle alpha (rad). ASSUMPTION (D-CONFIG-7): holes
/// every 10 deg from hole 1 = 20 deg to hole 5 = 60 deg (the metadata's alpha range). InputError
/// when alpha is not within 1e-6 rad of a hole.
std::int64_t pulleyHoleForAlpha(double alpha_rad);
/// Pulley device: slot number of a rail angle beta (rad). ASSUMPTION (D-CONFIG-7): slots every
/// 5 deg from slot 0 = -30 deg to slot 12 = +30 deg. InputError between slots or off the rail.
std::int64_t betaSlotForBeta(double beta_rad);

/// The settings-sheet configuration; fields that the kind does not use are dropped.
DeviceConfig makePassiveConfig(const PassiveInputs& in, const std::string& studio_version);

}  // namespace exo::config
