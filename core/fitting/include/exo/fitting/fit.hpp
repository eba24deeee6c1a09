#pragma once
// Fitting a wearer (SPEC 9): what a fitter types (stature, mass, sex, the tool, the task angle)
// and what each seed device needs set for it, computed with the engineer's own calls
// (project::Results, torque::solveBetaForPata, torque::calcLevelTable,
// config::passiveInputsFromPreset), so the fitting page, the report and the CLI agree with the
// torque view, `solve-beta` and `export`:
//
//   HIT-SASE (motorised)  beta for the task angle (set by the motor), and every level's torque,
//                         PATA and motor target
//   HIT-POSE (pulley)     beta rounded to the rail's slot and alpha's mounting hole, with the
//                         PATA error the rounding makes
//   spring-cam            the settings sheet (spring, hinge start angle)
//
// and for each: the assist at the task angle (N m and per cent of the load), the range of motion
// left to the wearer, the zero-torque zones, the warnings (fit_warnings.hpp) and a summary of a
// few sentences a fitter can read to the wearer. All values are SI.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/config/device_config.hpp"
#include "exo/project/results.hpp"
#include "exo/rom/design.hpp"
#include "exo/rom/ranges.hpp"
#include "exo/rom/torque_limits.hpp"
#include "exo/torque/metrics.hpp"
#include "exo/torque/preset.hpp"

namespace exo::fitting {

/// What the fitter enters.
struct FitRequest {
  WearerSpec wearer;
  double tool_mass_kg = 0.0;  ///< 0 = no tool; held at the hand
  /// Shoulder flexion the task is held at: the load case's default (120 deg, D-ONE-10).
  double task_rad = LoadCase{}.task_angle_rad;
  /// The semi-active device's level 1 follows the load with the tool (the fitter's choice);
  /// false: seed 002's rule, the arm alone (SPEC 9).
  bool target_with_tool = false;
  std::vector<DevicePart> device_parts;  ///< the device's parts on the arm (the project's)
  std::optional<double> back_length_m;   ///< HIT-SASE's fit measures, when measured
  std::optional<double> shoulder_width_m;
};

/// Metadata of HIT-SASE's fit measures, "back_length_m" (0.30-0.90 m) and
/// "shoulder_width_m" (0.20-0.70 m): what an editor accepts. The device's own fit ranges
/// (seed 002: 43.6-66.6 cm and 29.6-45.6 cm) are narrower; outside them is a warning.
const std::vector<ParamMeta>& fitMeasureParams();

/// The presets of the three seed devices, in the order the page lists them.
const std::vector<std::string>& fittingPresetNames();

/// The load case of the request: straight arm, the tool at the hand, the device's parts, the task
/// angle.
LoadCase loadCaseOf(const FitRequest& request);

/// One warning: a code for programs and a sentence for people (the page, the report, the CLI's
/// warnings[] and the device file's provenance show the same list).
struct FitWarning {
  std::string code;
  std::string text;
  bool caution = false;  ///< true: worth knowing (a caution); false: act on it (a warning)
};

/// One level of the semi-active device.
struct LevelFit {
  int level = 0;                    ///< 1 low, 2 medium, 3 high
  double peak_torque_Nm = 0.0;      ///< the level's peak
  double pata_rad = 0.0;            ///< where it peaks
  double assist_at_task_Nm = 0.0;   ///< its torque at the task angle
  double nut_travel_m = 0.0;        ///< motor target: nut position
  double motor_angle_rad = 0.0;     ///< motor shaft angle of that position
  std::int64_t encoder_counts = 0;  ///< and its encoder count
};

/// Everything the page shows for one device.
struct DeviceFit {
  std::string preset;     ///< preset name ("motorised_hit_sase")
  std::string title;      ///< the preset's title
  std::string mechanism;  ///< "motorised", "pulley" or "spring_cam"
  config::DeviceKind kind = config::DeviceKind::SemiActive;
  torque::ParamValues values;  ///< the fitted parameter set (what the torque view and export use)

  // The settings to make.
  std::optional<double> beta_exact_rad;     ///< rope devices: beta whose PATA is the task angle
  std::optional<double> beta_rad;           ///< what is set: the slot's beta (pulley), beta (motor)
  std::optional<std::int64_t> beta_slot;    ///< pulley: rail slot number
  std::optional<std::int64_t> pulley_hole;  ///< pulley: alpha's mounting hole
  std::optional<double> alpha_rad;          ///< pulley: that hole's alpha
  std::optional<config::PassiveSettings> sheet;  ///< passive devices: the settings sheet
  std::vector<LevelFit> levels;                  ///< semi-active: levels 1-3
  std::optional<double> pata_nut_travel_m;       ///< semi-active: the set-PATA stroke (mode -1)
  std::optional<std::int64_t> pata_encoder_counts;

  // What it gives.
  double pata_rad = 0.0;        ///< PATA of the set (level 1 for the semi-active device)
  double pata_error_rad = 0.0;  ///< pata_rad - task angle
  double peak_torque_Nm = 0.0;
  double load_at_task_Nm = 0.0;  ///< arm (and tool) load at the task angle
  double assist_at_task_Nm = 0.0;
  std::optional<double> assist_fraction;  ///< assist / load at the task angle
  /// Seed 002's target, 50 % of the arm's load at 90 deg, straight, no tool, and the same rule
  /// with the tool at the hand; the semi-active low level follows the one the request chose.
  double target_arm_Nm = 0.0;
  double target_with_tool_Nm = 0.0;
  bool target_with_tool = false;  ///< which one the setting follows
  double targetNm() const { return target_with_tool ? target_with_tool_Nm : target_arm_Nm; }
  /// The load (arm and tool) and the set's curve with its metrics and zones, 0-180 deg in
  /// 0.5 deg steps: project::Results', as the torque view shows them (widgets::showLoad).
  project::LoadResult load;
  project::MechanismResult assist;
  rom::RomRanges rom;                           ///< the exoskeleton's range of motion
  rom::SafetyCheck safety;                      ///< the 170 deg safety limit seen from the wearer
  std::vector<rom::ZeroTorqueZone> zero_zones;  ///< no-assist zones at the wearer's elevation

  std::vector<FitWarning> warnings;
  std::vector<std::string> summary;  ///< three to five sentences
  /// Set when the device cannot be fitted at all (a task above the safety limit for the rope
  /// devices): the reason; the numbers above are then not meaningful.
  std::string refusal;
};

/// Fits the device of `preset` (a "spring_cam", "pulley" or "motorised" preset) for `request`
/// with the shoulder structure `design`. InputError for an invalid wearer, tool or task angle
/// (naming the field, the value and the range).
DeviceFit fitDevice(const FitRequest& request, const torque::Preset& preset,
                    const rom::RomDesign& design = {});

/// One setting to make on the device, in words: "Rail slot", "7 (beta 5°; ...)".
struct SettingLine {
  std::string label;
  std::string value;
};

/// The target the setting follows, in words with its number: "4.0 N·m: half of the arm alone
/// at 90° (the usual rule); with the tool it would be 11.0 N·m", or the tool-inclusive one.
std::string describeTarget(const FitRequest& request, const DeviceFit& f);

/// Every setting of `f` as the page, the report and the CLI's text list it (levels included).
std::vector<SettingLine> describeSettings(const DeviceFit& f);

}  // namespace exo::fitting
