#pragma once
// The content of a device configuration file (SPEC 7), as typed values in SI units. The file
// layout (keys, units, ranges) is described once in schema.hpp; codec.hpp converts between
// this struct and the JSON body. Format version 2 (docs/decisions.md D-CONFIG-1).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "exo/anthropometry/device_part.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/config/level_table.hpp"

namespace exo::config {

inline constexpr int kFormatVersion = 2;        ///< what this studio writes
inline constexpr int kOldestFormatVersion = 1;  ///< oldest version the reader migrates
inline constexpr const char* kFormatName = "exostudio-device-config";

/// Which device reads the file. The semi-active device gets levels, controller and free mode;
/// the passive devices get a settings sheet (D-CONFIG-7).
enum class DeviceKind { SemiActive, PassivePulley, PassiveSpringCam };
std::string toString(DeviceKind kind);  ///< "semi_active", "passive_pulley", "passive_spring_cam"
DeviceKind parseDeviceKind(const std::string& name);  ///< InputError for other names

struct DeviceIdentity {
  DeviceKind kind = DeviceKind::SemiActive;
  std::string model = "HIT-SASE";
  std::string serial = "unassigned";
  std::string firmware_min_version = "1.0.0";  ///< oldest firmware that may load the file
  std::string firmware_max_version = "1.999.999";
  bool operator==(const DeviceIdentity&) const = default;
};

/// A device part on the arm as the file records it for level 1's target (D-PART-8): its mass
/// as a point at its centre of mass along the segment, which is all the target's straight arm
/// at 90 deg sees of it.
struct PartRecord {
  ArmSegment segment = ArmSegment::kUpperArm;
  double mass_kg = 0.0;
  double com_m = 0.0;  ///< COM along the segment from its proximal joint (m)
  bool operator==(const PartRecord&) const = default;
};

/// The records of `parts` (resolvePart's COM along the segment), and the point-mass parts of
/// `records` ("part 1", "part 2", ...): the same target torque either way.
std::vector<PartRecord> partRecordsOf(const std::vector<DevicePart>& parts);
std::vector<DevicePart> devicePartsOf(const std::vector<PartRecord>& records);

struct WearerRecord {
  WearerSpec spec;
  double load_torque_90deg_Nm = 0.0;  ///< tau_load(90 deg), straight arm, no tool (N m)
  /// Present when the fitter chose the tool-inclusive target: level 1 is 50 % of the load at
  /// 90 deg with a tool of this mass at the hand (kg). Absent: seed 002's rule, the arm alone.
  std::optional<double> target_tool_mass_kg;
  /// The device's parts on the arm that level 1's target carries too (semi-active; empty: none,
  /// and the key is absent).
  std::vector<PartRecord> target_device_parts;
  bool operator==(const WearerRecord&) const = default;
};

/// Semi-active: the rail angle and the PATA it gives. task_angle is the angle the PATA was
/// chosen for (empty when beta was set directly).
struct PataRecord {
  std::optional<double> task_angle_rad;
  double pata_rad = 0.0;
  double beta_rad = 0.0;
  bool operator==(const PataRecord&) const = default;
};

/// Semi-active: the constants the device needs to turn levels into motor moves.
struct MechanismRecord {
  double spring_stiffness_N_per_m = 12000.0;
  double wire_preload_m = 0.005;
  double level_step_m = 0.006;
  Drive drive;
  bool operator==(const MechanismRecord&) const = default;
};

/// Semi-active: the motor position loop (PID with velocity and acceleration feed-forward) and
/// its move profile. The loop maps motor-shaft position error (rad) to motor current (A).
struct ControllerGains {
  double control_rate_Hz = 1000.0;
  double kp_A_per_rad = 0.05;
  double ki_A_per_rad_s = 0.5;
  double kd_A_s_per_rad = 0.0005;
  double velocity_ff_A_s_per_rad = 0.0002;
  double acceleration_ff_A_s2_per_rad = 0.00001;
  double max_velocity_rad_per_s = 1000.0;        ///< motor shaft (about 9500 rpm)
  double max_acceleration_rad_per_s2 = 20000.0;  ///< motor shaft
  double current_limit_A = 1.0;
  bool operator==(const ControllerGains&) const = default;
};

/// Safety and physical limits the device enforces (and the export checks).
struct HardLimits {
  double max_assist_torque_Nm = 15.0;           ///< no level may exceed this
  double max_load_fraction = 1.0;               ///< level torque / tau_load(90 deg) at most this
  double max_flexion_rad = 2.9670597283903604;  ///< 170 deg, the safety limit (SPEC 4.2)
  double nut_travel_min_m = -0.080;  ///< semi-active: screw stroke (ASSUMPTION, D-CONFIG-10)
  double nut_travel_max_m = 0.060;
  double max_spring_extension_m = 0.050;  ///< semi-active: spring group (ASSUMPTION)
  bool operator==(const HardLimits&) const = default;
};

/// Passive devices: the settings sheet. pulley_hole/beta_slot belong to the pulley device,
/// hinge_start_angle to the spring-cam device.
struct PassiveSettings {
  std::string spring_part = "unspecified";
  double spring_stiffness_N_per_m = 12000.0;
  double pretension_m = 0.030;
  std::optional<std::int64_t> pulley_hole;      ///< mounting hole number of pulley 2 (alpha)
  std::optional<double> pulley_hole_angle_rad;  ///< alpha of that hole
  std::optional<std::int64_t> beta_slot;        ///< slot number on the guide rail
  std::optional<double> beta_rad;               ///< beta of that slot
  std::optional<double> hinge_start_angle_rad;  ///< alpha_0 of the spring-cam device
  bool operator==(const PassiveSettings&) const = default;
};

struct DeviceConfig {
  int format_version = kFormatVersion;
  std::string studio_version;
  DeviceIdentity device;
  WearerRecord wearer;
  HardLimits limits;
  // Semi-active only:
  std::optional<PataRecord> pata;
  std::optional<MechanismRecord> mechanism;
  std::string levels_model;   ///< the torque model that computed levels
  std::vector<Level> levels;  ///< levels 1..3 (free mode is in free_mode)
  std::optional<Level> free_mode;
  std::optional<ControllerGains> controller;
  // Passive only:
  std::optional<PassiveSettings> settings;
  bool operator==(const DeviceConfig&) const = default;
};

}  // namespace exo::config
