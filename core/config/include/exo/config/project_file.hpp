#pragma once
// The studio's project file (*.exoproj, MIME type application/x-exostudio-project): what a user
// is designing, saved and opened as a whole. JSON with named keys in SI units:
//
//   {"format": "exostudio-project", "version": 1,
//    "wearer": {"height_m": 1.75, "mass_kg": 70, "sex": "m", "table": "winter"},
//    "task": {"elbow_flexion_rad": 0, "tool_mass_kg": 0, "tool_distance_m": null,
//             "device_masses": [{"name": "cuff", "mass_kg": 0.08, "distance_m": 0.13}],
//             "task_angle_rad": 2.0944},
//    "mechanism": {"id": "pulley", "preset": "pulley_hit_pose", "params": {"beta": 0.1}},
//    "rom_design": {"phi_rad": 0.2618, "dv_m": 0.08, "db_m": 0.01, "duser_m": 0.16,
//                   "dexo_m": 0.16, "arm_clearance_m": 0.045}}
//
// "task.task_angle_rad" (the shoulder flexion the task is held at) is optional on reading: older
// files get 120 deg. "mechanism" is optional; its params are checked by the torque layer that
// applies them. "rom_design" (the shoulder structure of the range-of-motion view, keys from
// rom::romDesignParams()) is optional on reading: files from before it get the default design.
// "controller" (optional, {key: SI value}) holds the controller preview's settings the user
// changed, keys from control::controllerSettingsFrom's tables; absent keys take the defaults.
// Reading never crashes and never half-applies: it returns a whole project or an error that
// names the file, the key and the problem. Saving is atomic.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/rom/design.hpp"

namespace exo::config {

inline constexpr int kProjectFormatVersion = 1;

/// The mechanism chosen in a project: which one, the preset it started from, its values (SI).
struct ProjectMechanism {
  std::string id;
  std::string preset;
  std::map<std::string, double> params;
  bool operator==(const ProjectMechanism&) const = default;
};

struct Project {
  WearerSpec wearer;
  LoadCase task;
  std::optional<ProjectMechanism> mechanism;
  rom::RomDesign rom_design;  ///< the shoulder structure checked in the range-of-motion view
  std::map<std::string, double> controller;  ///< controller preview settings (SI), by key
  bool operator==(const Project&) const = default;
};

/// The project as JSON text (sorted keys, 2-space indent, ends with a newline).
std::string formatProject(const Project& project);

/// Parses and validates project JSON. Throws InputError whose message names `source` (a path or
/// "<memory>"), the key and the problem: malformed JSON (with its byte position), wrong format
/// name, a version newer than this studio reads, a missing or mistyped key, an out-of-range
/// value (via the wearer and load-case checks).
Project parseProject(const std::string& text, const std::string& source = "<memory>");

/// Reads a project file (InputError as parseProject; a missing file names the path).
Project readProject(const std::string& path);

/// Writes a project file atomically: a crash never leaves a half-written project.
void writeProject(const std::string& path, const Project& project);

}  // namespace exo::config
