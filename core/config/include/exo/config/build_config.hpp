#pragma once
// Building a configuration from what the fitter enters (the export's model side). The level
// table comes in as a LevelTable value from whichever torque model computed it.

#include <optional>
#include <string>

#include "exo/anthropometry/wearer.hpp"
#include "exo/config/device_config.hpp"
#include "exo/config/level_table.hpp"

namespace exo::config {

/// Inputs of the semi-active device's file. SI units.
struct SemiActiveInputs {
  WearerSpec wearer;
  std::optional<double> task_angle_rad;  ///< recorded in pata when the PATA was chosen for a task
  DeviceIdentity device;                 ///< kind is forced to SemiActive
  MechanismRecord mechanism;
  ControllerGains controller;
  HardLimits limits;
};

/// The configuration for `in` with the level table `table` (levels[0] free mode, then 1..3).
/// Throws InputError for a bad wearer or a table without levels 0..3. Does not validate
/// against limits (validateConfig does); reals are canonicalized.
DeviceConfig makeSemiActiveConfig(const SemiActiveInputs& in, const LevelTable& table,
                                  const std::string& studio_version);

/// Inputs of a passive device's settings sheet.
struct PassiveInputs {
  WearerSpec wearer;
  DeviceIdentity device;  ///< kind PassivePulley or PassiveSpringCam
  PassiveSettings settings;
  HardLimits limits;
};

/// Defaults of the settings sheet for a passive kind: seed 001 (K = 12 N/mm, L_i = 30 mm,
/// alpha = 40 deg, beta = 0) or seed 000 (k = 13.5 N/mm). InputError for the semi-active kind.
PassiveInputs defaultPassiveInputs(DeviceKind kind);

/// The settings-sheet configuration; fields that the kind does not use are dropped.
DeviceConfig makePassiveConfig(const PassiveInputs& in, const std::string& studio_version);

}  // namespace exo::config
