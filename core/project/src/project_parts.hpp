#pragma once
// A device part as the project file stores it (task.device_parts[i]):
//   {"name": "cuff", "segment": "upper_arm", "mass_kg": 0.08, "distance_m": 0.13,
//    "mesh": null}
// or, for a part from the device's CAD, "mesh": {"file": "cuff.stl", "unit": "mm",
//   "material": "pa12" (empty: a typed mass), "volume_m3": ..., "com_m": [x, y, z],
//   "inertia_m5": [xx, yy, zz, xy, yz, zx], "rotation_rad": [x, y, z]}: the mesh's mass
// properties at unit density as read when it was imported, so the project opens without the
// mesh file (docs/decisions.md D-PART-3). Files before issue 12 hold "device_masses" (name,
// mass_kg, distance_m on the upper arm): read as plain parts on the upper arm (D-PART-5).
// Private to core/config.

#include <nlohmann/json.hpp>
#include <string>

#include "exo/anthropometry/device_part.hpp"

namespace exo::project {

nlohmann::json partToJson(const DevicePart& part);

/// The part, or an empty optional and `why` saying what is missing or mistyped (the ranges are
/// checkDevicePart's). `legacy`: a "device_masses" entry (no segment, no mesh).
std::optional<DevicePart> partFromJson(const nlohmann::json& j, bool legacy, std::string& why);

}  // namespace exo::project
