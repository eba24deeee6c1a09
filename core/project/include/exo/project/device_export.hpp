#pragma once
// One export path from a mechanism preset to a signed device file, shared by
// `exostudio-cli export` and the studio's File > Export device configuration (SPEC 7):
//
//   exportInputsFromPreset  the device kind's inputs from its preset (before the fitter's edits)
//   buildDeviceConfig       the configuration: semi-active level table of core/torque's
//                           motorised model for the wearer and rail setting, or the passive
//                           settings sheet (not yet validated)
//   exportAndVerify         validate (every reason), sign, write atomically, read back as the
//                           device does (readBackAsDevice)
//   loadOrCreateKeyPair     the studio's Ed25519 pair, created on first use (secret key 0600)
//
// Everything is SI; the messages of bad input name the field, the value and the range.

#include <optional>
#include <string>

#include "exo/anthropometry/wearer.hpp"
#include "exo/config/build_config.hpp"
#include "exo/config/config_file.hpp"
#include "exo/config/crypto.hpp"
#include "exo/config/device_config.hpp"
#include "exo/config/diff.hpp"
#include "exo/config/key_files.hpp"
#include "exo/config/level_table.hpp"
#include "exo/control/controller_settings.hpp"
#include "exo/torque/preset.hpp"

namespace exo::project {

/// What an export starts from. Only the part of `kind` is used.
struct ExportInputs {
  config::DeviceKind kind = config::DeviceKind::SemiActive;
  config::SemiActiveInputs semi;  ///< semi-active: identity, gains, limits from the model
  torque::ParamValues model;      ///< semi-active: the motorised set (SI, params() order)
  /// Semi-active: the controller the file's controller section carries (the preview's settings;
  /// the studio's project keeps them). An unstable loop is refused (D-STUDIO-CONTROL-1/2).
  control::ControllerSettings controller;
  config::PassiveInputs passive;  ///< passive: identity, settings sheet, limits
  config::DeviceIdentity& identity() {
    return kind == config::DeviceKind::SemiActive ? semi.device : passive.device;
  }
  config::HardLimits& limits() {
    return kind == config::DeviceKind::SemiActive ? semi.limits : passive.limits;
  }
};

/// One controller gain of the device file: its key under "controller." and the preview setting
/// (control::toMap key) it is taken from. One table for the export, the CLI's --set and tests.
struct ControllerGainKey {
  const char* file_key;      ///< e.g. "kp_A_per_rad"
  const char* settings_key;  ///< e.g. "kp_A_per_rad" (loop) or "max_current_A" (drive)
  double config::ControllerGains::*member;
};
const std::vector<ControllerGainKey>& controllerGainKeys();

/// The motor loop settings the semi-active file carries, from the controller settings. Each
/// value is checked against the file format's range (InputError naming "controller.<key>").
config::ControllerGains controllerGainsOf(const control::ControllerSettings& settings);

/// The default preset of a kind: kSemiActivePreset, "pulley_hit_pose" or "spring_cam".
std::string defaultPresetName(config::DeviceKind kind);

/// The device kind a mechanism id exports as: "motorised" -> semi-active, "pulley" -> passive
/// pulley, "spring_cam" -> passive spring-cam; nullopt for any other id.
std::optional<config::DeviceKind> deviceKindForMechanism(const std::string& mechanism_id);
/// Its inverse, from the same one table: the mechanism id a device kind is built on.
std::string mechanismForDeviceKind(config::DeviceKind kind);

/// The inputs of `kind` from `preset` (its params as given, so a studio passes the project's
/// edited values). Semi-active: limits from the model (semiActiveLimitsOf). Passive:
/// passiveInputsFromPreset. InputError (field "preset") when the preset does not fit the kind.
ExportInputs exportInputsFromPreset(config::DeviceKind kind, const torque::Preset& preset);

/// Where the semi-active rod is set: the task angle the PATA must match, or beta directly (rad),
/// or both: beta sets the rod and the task angle is recorded (pata.task_angle_rad) as the task
/// the fitter set it for (the studio's case: its beta is the one on the plot).
/// The passive pulley device takes beta (its slot) too.
struct RailSetting {
  std::optional<double> task_rad;  ///< 0-180 deg, within the model's reachable PATA range
  std::optional<double> beta_rad;  ///< -30 to 30 deg
};

struct BuiltConfig {
  config::DeviceConfig config;
  std::optional<config::DeviceLevelTable>
      levels;  ///< semi-active: the model's table the file stores
};

/// The configuration of `in` for `wearer`. Semi-active: needs the task angle or beta
/// (InputError "task_deg" otherwise); the mechanism record comes from the model, the spring's
/// safe extension follows the model's travel_max unless `spring_limit_given`, the controller
/// section is controllerGainsOf(in.controller) and an unstable loop is refused (InputError
/// "controller"). Passive: the pulley device takes beta (slot), the spring-cam device no
/// rail setting. Not validated (exportAndVerify does); InputError for bad input.
BuiltConfig buildDeviceConfig(ExportInputs in, const Wearer& wearer, const RailSetting& rail,
                              bool spring_limit_given, const std::string& studio_version);

/// Validates `config` (UnsafeConfigError listing every reason, nothing written), signs it with
/// `secret`, writes it to `path` atomically and reads it back as the device does (signature with
/// the secret's own public key, checksum, validation). Returns the read-back result (ok; sha256,
/// key_id). std::runtime_error when it cannot be written or does not read back.
config::ReadResult exportAndVerify(const std::string& path, const config::DeviceConfig& config,
                                   const config::SecretKey& secret);

/// The file at `path` read as the device reads it, its signature checked with `key`;
/// std::runtime_error ("the written file does not read back: ...") unless it reads back ok.
/// The last step of every export (exportAndVerify, exportDevice).
config::ReadResult readBackAsDevice(const std::string& path, const config::PublicKey& key);

/// The studio's key pair in `paths`.
struct StudioKey {
  config::KeyPaths paths;
  config::SecretKey secret;
  config::PublicKey public_key;
  bool created = false;  ///< true when this call generated and wrote the pair
};

/// Loads the pair of `paths`, or generates and writes it (writeKeyPair: directory created,
/// secret key mode 0600) when neither file exists. InputError when only one of the two files
/// exists or the secret key file is readable by others; std::runtime_error when it cannot be
/// read or written.
StudioKey loadOrCreateKeyPair(const config::KeyPaths& paths);

}  // namespace exo::project
