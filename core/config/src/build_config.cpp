#include "exo/config/build_config.hpp"

#include <cmath>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/config/codec.hpp"
#include "exo/torque/mechanism.hpp"

namespace exo::config {

namespace {
WearerRecord wearerRecord(const WearerSpec& spec, const AssistTarget& target = {}) {
  const Wearer w = makeWearer(spec);  // InputError names the field
  WearerRecord r{spec, calcReferenceLoad(w), std::nullopt, {}};
  if (target.with_tool) r.target_tool_mass_kg = target.tool_mass_kg;
  r.target_device_parts = partRecordsOf(target.device_parts);  // D-PART-8
  return r;
}
}  // namespace

DeviceConfig makeSemiActiveConfig(const SemiActiveInputs& in, const DeviceLevelTable& table,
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
  c.wearer = wearerRecord(in.wearer, in.target);
  c.limits = in.limits;
  c.pata = PataRecord{in.task_angle_rad, table.pata_rad, table.beta_rad};
  c.mechanism = in.mechanism;
  c.levels_model = table.model;
  c.levels.assign(table.levels.begin() + 1, table.levels.end());
  c.free_mode = table.levels[0];
  c.controller = in.controller;
  return canonicalized(c);
}

std::string passivePresetName(DeviceKind kind) {
  if (kind == DeviceKind::PassivePulley) return "pulley_hit_pose";
  if (kind == DeviceKind::PassiveSpringCam) return "spring_cam";
  throw InputError("device.kind", "the semi-active device has no settings sheet");
}

namespace {
// Number of the grid point `x` sits on (first = `first` at `x0`, spacing `step`), or InputError.
std::int64_t gridNumber(const std::string& field, const std::string& what, double x, double x0,
                        double step, std::int64_t first, std::int64_t last) {
  const double k = (x - x0) / step;
  const auto n = static_cast<std::int64_t>(std::llround(std::isfinite(k) ? k : -1e9));
  if (!std::isfinite(x) || n < 0 || n > last - first ||
      std::fabs(x - (x0 + static_cast<double>(n) * step)) > 1e-6)
    throw InputError(
        field, field + " = " + formatNumber(radToDeg(x), 6) + " deg is not on a " + what + ": " +
                   what + "s are " + formatNumber(radToDeg(step)) + " deg apart from " +
                   formatNumber(radToDeg(x0)) + " to " +
                   formatNumber(radToDeg(x0 + static_cast<double>(last - first) * step)) + " deg");
  return first + n;
}

double presetValue(const torque::Preset& preset, const std::string& key) {
  return torque::getParam(*torque::makeMechanism(preset.mechanism), preset.params, key);
}
}  // namespace

// docs/decisions.md D-CONFIG-7 (hole and slot numbering are assumptions).
std::int64_t pulleyHoleForAlpha(double alpha_rad) {
  return gridNumber("settings.pulley_hole_angle_rad", "pulley hole", alpha_rad, degToRad(20.0),
                    degToRad(10.0), 1, 5);
}

std::int64_t betaSlotForBeta(double beta_rad) {
  return gridNumber("settings.beta_rad", "rail slot", beta_rad, degToRad(-30.0), degToRad(5.0), 0,
                    12);
}

PassiveInputs passiveInputsFromPreset(DeviceKind kind, const torque::Preset& preset) {
  const std::string expected = kind == DeviceKind::PassivePulley      ? "pulley"
                               : kind == DeviceKind::PassiveSpringCam ? "spring_cam"
                                                                      : "";
  if (expected.empty())
    throw InputError("device.kind", "the semi-active device has no settings sheet");
  if (preset.mechanism != expected)
    throw InputError("preset", preset.origin + ": mechanism '" + preset.mechanism +
                                   "' does not fit the " + toString(kind) + " device (expected '" +
                                   expected + "')");
  PassiveInputs in;
  in.device.kind = kind;
  PassiveSettings& s = in.settings;
  const double k = presetValue(preset, "k");
  s.spring_stiffness_N_per_m = k;
  if (kind == DeviceKind::PassivePulley) {
    in.device.model = "HIT-POSE";
    s.spring_part = "3x-" + formatNumber(k / 3000.0, 6) + "N-per-mm";  // K = 3 k_s (seed 001)
    s.pretension_m = presetValue(preset, "li");
    s.pulley_hole_angle_rad = presetValue(preset, "alpha");
    s.pulley_hole = pulleyHoleForAlpha(*s.pulley_hole_angle_rad);
    s.beta_rad = presetValue(preset, "beta");
    s.beta_slot = betaSlotForBeta(*s.beta_rad);
  } else {
    in.device.model = "Ding-2023-Bowden";
    s.spring_part = "compression-" + formatNumber(k / 1000.0, 6) + "N-per-mm";
    s.pretension_m =
        0.0;  // the spring is relaxed at alpha_0 (spring_cam.cpp); l0 is free cable travel
    s.hinge_start_angle_rad = presetValue(preset, "alpha_0");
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
      throw InputError("settings",
                       "the pulley device's sheet needs pulley_hole, pulley_hole_angle_rad, "
                       "beta_slot and beta_rad");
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
