#pragma once
// Shared inputs of the core/config tests: a sample configuration per device kind, one key pair
// per test binary, temporary directories.

#include <string>

#include "exo/config/crypto.hpp"
#include "exo/config/device_config.hpp"
#include "exo/project/device_export.hpp"
#include "exo/torque/preset.hpp"

namespace exo::config::fixture {
using namespace exo::project;

/// The shipped presets (assets/presets) through the shared reader.
const torque::Preset& motorisedPreset();  ///< motorised_hit_sase
const torque::Preset& pulleyPreset();     ///< pulley_hit_pose
const torque::Preset& springCamPreset();  ///< spring_cam

/// Semi-active, 1.75 m 85 kg male (SPEC table III row 1), the model's PATA at `task_deg`.
DeviceConfig sampleSemiActive(double task_deg = 120.0, double height_m = 1.75,
                              double mass_kg = 85.0);
DeviceConfig samplePulley();
/// The semi-active export of a 1.75 m male of `mass_kg` with level 1 following `target`, the
/// model's PATA at 110 deg (the export path the studio and the CLI take).
BuiltConfig exportSemiActive(const AssistTarget& target, double mass_kg = 70.0);
DeviceConfig sampleSpringCam();

/// A key pair made once per process.
const KeyPair& testKeys();
/// A second, different key pair.
const KeyPair& otherKeys();

/// A fresh empty directory under the temp directory.
std::string freshDir(const std::string& name);

}  // namespace exo::config::fixture
