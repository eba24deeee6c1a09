#include "exo/config/build_config.hpp"

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/config/codec.hpp"

namespace exo::config {

namespace {
WearerRecord wearerRecord(const WearerSpec& spec) {
  const Wearer w = makeWearer(spec);  // InputError names the field
  return {spec, calcTargetTorque(w, 1.0)};
}
}  // namespace

DeviceConfig makeSemiActiveConfig(const SemiActiveInputs& in, const LevelTable& table,
                                  const std::string& studio_version) {
  if (table.levels.size() != 4)
    throw InputError("levels", "the level table has " + std::to_string(table.levels.size()) +
                                   " rows: expected free mode and levels 1 to 3");
  for (std::size_t i = 0; i < 4; ++i)
    if (table.levels[i].level != static_cast<int>(i))
      throw InputError("levels", "level table row " + std::to_string(i) + " is level " +
                                     std::to_string(table.levels[i].level));
  DeviceConfig c;
  c.studio_version = studio_version;
  c.device = in.device;
  c.device.kind = DeviceKind::SemiActive;
  c.wearer = wearerRecord(in.wearer);
  c.limits = in.limits;
  c.pata = PataRecord{in.task_angle_rad, table.pata_rad, table.beta_rad};
  c.mechanism = in.mechanism;
  c.levels_model = table.model;
  c.levels.assign(table.levels.begin() + 1, table.levels.end());
  c.free_mode = table.levels[0];
  c.controller = in.controller;
  return canonicalized(c);
}

// docs/decisions.md D-CONFIG-7 (hole and slot numbering are assumptions).
PassiveInputs defaultPassiveInputs(DeviceKind kind) {
  PassiveInputs in;
  in.device.kind = kind;
  if (kind == DeviceKind::PassivePulley) {
    in.device.model = "HIT-POSE";
    in.settings.spring_part = "3x-4N-per-mm";
    in.settings.spring_stiffness_N_per_m = 12000.0;  // K = 3 k_s = 12 N/mm (seed 001)
    in.settings.pretension_m = 0.030;                // L_i = 30 mm
    in.settings.pulley_hole = 3;                     // ASSUMPTION: hole 3 is alpha = 40 deg
    in.settings.pulley_hole_angle_rad = degToRad(40.0);
    in.settings.beta_slot = 6;                       // ASSUMPTION: slots every 5 deg from -30
    in.settings.beta_rad = 0.0;
  } else if (kind == DeviceKind::PassiveSpringCam) {
    in.device.model = "Ding-2023-Bowden";
    in.settings.spring_part = "compression-13.5N-per-mm";
    in.settings.spring_stiffness_N_per_m = 13500.0;  // k = 13.5 N/mm (seed 000)
    in.settings.pretension_m = 0.0;
    in.settings.hinge_start_angle_rad = degToRad(145.0);  // zero torque from about 145 deg
  } else {
    throw InputError("device.kind", "the semi-active device has no settings sheet");
  }
  return in;
}

DeviceConfig makePassiveConfig(const PassiveInputs& in, const std::string& studio_version) {
  if (in.device.kind == DeviceKind::SemiActive)
    throw InputError("device.kind", "makePassiveConfig needs a passive device kind");
  DeviceConfig c;
  c.studio_version = studio_version;
  c.device = in.device;
  c.wearer = wearerRecord(in.wearer);
  c.limits = in.limits;
  PassiveSettings s = in.settings;
  if (in.device.kind == DeviceKind::PassivePulley) {
    s.hinge_start_angle_rad.reset();
    if (!s.pulley_hole || !s.pulley_hole_angle_rad || !s.beta_slot || !s.beta_rad)
      throw InputError("settings", "the pulley device's sheet needs pulley_hole, pulley_hole_angle_rad, beta_slot and beta_rad");
  } else {
    s.pulley_hole.reset();
    s.pulley_hole_angle_rad.reset();
    s.beta_slot.reset();
    s.beta_rad.reset();
    if (!s.hinge_start_angle_rad)
      throw InputError("settings", "the spring-cam device's sheet needs hinge_start_angle_rad");
  }
  c.settings = s;
  return canonicalized(c);
}

}  // namespace exo::config
