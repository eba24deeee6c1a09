#pragma once
// TEMPORARY (torque-b): reads the two presets of the rope generators, pulley_hit_pose and
// motorised_hit_sase, from assets/presets/<name>.json with nlohmann::json. It exists only so
// that torque-b's CLI commands work before the shared preset reader (torque-a) is merged; at
// merge the lead replaces its callers with the shared reader and deletes this file and
// pulley_preset.cpp.

#include <memory>
#include <string>

#include "exo/torque/mechanism.hpp"

namespace exo::torque {

struct RopePreset {
  std::string name;
  std::string title;
  std::unique_ptr<Mechanism> mechanism;  ///< PulleyMechanism or MotorisedMechanism
  ParamValues params;                    ///< SI, in params() order; missing keys take defaults
};

/// Reads `<asset_dir>/presets/<name>.json`. InputError naming the preset and the problem (unknown
/// preset, unreadable file, bad JSON, unknown mechanism or key, out-of-range or invalid values).
RopePreset readRopePreset(const std::string& asset_dir, const std::string& name);

/// The rope presets this reader knows.
const char* ropePresetNames();

}  // namespace exo::torque
