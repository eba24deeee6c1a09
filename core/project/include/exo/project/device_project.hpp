#pragma once
// What a device file holds, as a project (issue 11: the Compare view compares a project with a
// device file by the project's own fields). The file's wearer, its target rule, its task angle
// and the generator settings it stores (stiffness, pretension, alpha, beta, alpha_0) replace
// those of `base`; what a device file does not store (the task's elbow, the ROM design, the
// generator's geometry beyond those settings) stays `base`'s, so the diff shows only what the
// file can say (docs/decisions.md D-COMPARE-3).

#include "exo/config/device_config.hpp"
#include "exo/project/project_file.hpp"

namespace exo::project {

/// `base` with the device's stored values. The generator is the kind's default preset
/// (defaultPresetName) when `base`'s mechanism is of another kind.
Project projectFromDevice(const config::DeviceConfig& device, const Project& base);

}  // namespace exo::project
