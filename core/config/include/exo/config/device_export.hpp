#pragma once
// One export path from a mechanism preset to a signed device file, shared by
// `exostudio-cli export` and the studio's File > Export device configuration (SPEC 7):
//
//   exportInputsFromPreset  the device kind's inputs from its preset (before the fitter's edits)
//   buildDeviceConfig       the configuration: semi-active level table of core/torque's
//                           motorised model for the wearer and rail setting, or the passive
//                           settings sheet (not yet validated)
//   exportAndVerify         validate (every reason), sign, write atomically, read back as the
//                           device does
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
#include "exo/config/key_files.hpp"
#include "exo/config/level_table.hpp"
#include "exo/torque/preset.hpp"

namespace exo::config {

/// What an export starts from. Only the part of `kind` is used.
struct ExportInputs {
  DeviceKind kind = DeviceKind::SemiActive;
  SemiActiveInputs semi;       ///< semi-active: identity, gains, limits from the model
  torque::ParamValues model;   ///< semi-active: the motorised set (SI, params() order)
  PassiveInputs passive;       ///< passive: identity, settings sheet, limits
  DeviceIdentity& identity() { return kind == DeviceKind::SemiActive ? semi.device : passive.device; }
  HardLimits& limits() { return kind == DeviceKind::SemiActive ? semi.limits : passive.limits; }
};

/// The default preset of a kind: kSemiActivePreset, "pulley_hit_pose" or "spring_cam".
std::string defaultPresetName(DeviceKind kind);

/// The device kind a mechanism id exports as: "motorised" -> semi-active, "pulley" -> passive
/// pulley, "spring_cam" -> passive spring-cam; nullopt for any other id.
std::optional<DeviceKind> deviceKindForMechanism(const std::string& mechanism_id);

/// The inputs of `kind` from `preset` (its params as given, so a studio passes the project's
/// edited values). Semi-active: limits from the model (semiActiveLimitsOf). Passive:
/// passiveInputsFromPreset. InputError (field "preset") when the preset does not fit the kind.
ExportInputs exportInputsFromPreset(DeviceKind kind, const torque::Preset& preset);

/// Where the semi-active rod is set: the task angle the PATA must match, or beta directly (rad).
/// The passive pulley device takes beta (its slot) too.
struct RailSetting {
  std::optional<double> task_rad;  ///< 0-180 deg, within the model's reachable PATA range
  std::optional<double> beta_rad;  ///< -30 to 30 deg
};

struct BuiltConfig {
  DeviceConfig config;
  std::optional<LevelTable> levels;  ///< semi-active: the model's table the file stores
};

/// The configuration of `in` for `wearer`. Semi-active: needs the task angle or beta
/// (InputError "task_deg" otherwise; both is refused too); the mechanism record comes from the
/// model and the spring's safe extension follows the model's travel_max unless
/// `spring_limit_given`. Passive: the pulley device takes beta (slot), the spring-cam device no
/// rail setting. Not validated (exportAndVerify does); InputError for bad input.
BuiltConfig buildDeviceConfig(ExportInputs in, const Wearer& wearer, const RailSetting& rail,
                              bool spring_limit_given, const std::string& studio_version);

/// Validates `config` (UnsafeConfigError listing every reason, nothing written), signs it with
/// `secret`, writes it to `path` atomically and reads it back as the device does (signature with
/// the secret's own public key, checksum, validation). Returns the read-back result (ok; sha256,
/// key_id). std::runtime_error when it cannot be written or does not read back.
ReadResult exportAndVerify(const std::string& path, const DeviceConfig& config, const SecretKey& secret);

/// The studio's key pair in `paths`.
struct StudioKey {
  KeyPaths paths;
  SecretKey secret;
  PublicKey public_key;
  bool created = false;  ///< true when this call generated and wrote the pair
};

/// Loads the pair of `paths`, or generates and writes it (writeKeyPair: directory created,
/// secret key mode 0600) when neither file exists. InputError when only one of the two files
/// exists or the secret key file is readable by others; std::runtime_error when it cannot be
/// read or written.
StudioKey loadOrCreateKeyPair(const KeyPaths& paths);

}  // namespace exo::config
