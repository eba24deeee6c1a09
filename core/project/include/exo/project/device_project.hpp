#pragma once
// What a device file holds, as a project (issue 11: the Compare view compares a project with a
// device file by the project's own fields). The file's wearer, its target rule, its task angle
// and the generator settings it stores (stiffness, pretension, alpha, beta, alpha_0) replace
// those of `base`; what a device file does not store (the task's elbow, the ROM design, the
// generator's geometry beyond those settings) stays `base`'s, so the diff shows only what the
// file can say (docs/decisions.md D-COMPARE-3).

#include "exo/config/device_config.hpp"
#include "exo/project/export_device.hpp"
#include "exo/project/project_file.hpp"
#include "exo/torque/preset.hpp"

namespace exo::project {

/// `base` with the device's stored values. The generator is the kind's default preset
/// (defaultPresetName) when `base`'s mechanism is of another kind.
Project projectFromDevice(const config::DeviceConfig& device, const Project& base);

/// The other way: what the device file takes from `project`, whose generator is `preset` (the
/// request's inputs, rail setting and wearer; the caller adds the path, the key and the
/// version). The kind's inputs from the preset with the project's values (mechanismValuesOf:
/// tau_low follows the wearer, as the torque view shows it). Semi-active: the project's
/// controller settings (D-STUDIO-CONTROL-2), its beta (D-STUDIO-CONTROL-4), its task angle
/// recorded as the task the rod was set for, and its target (what level 1 follows).
/// InputError (field "mechanism") when the project has no generator or one without a device file.
ExportRequest exportInputsOf(const Project& project, const torque::Preset& preset);

}  // namespace exo::project
