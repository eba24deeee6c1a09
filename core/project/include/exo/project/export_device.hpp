#pragma once
// The export of a device file as one call, for both front ends (review item 4, D-ONE-16):
// `exostudio-cli export` maps its flags onto an ExportRequest, the studio maps its project
// (exportInputsOf, device_project.hpp); both only format the ExportReport.
//
//   1. buildDeviceConfig (device_export.hpp): the configuration from the inputs;
//   2. config::validateConfig once, before anything is touched: every reason is returned;
//   3. the key pair: loaded, or created on first use (the studio's choice);
//   4. a file already at the path is kept as PATH.previous; the new file is signed and written
//      atomically;
//   5. the file is read back as the device reads it (signature, checksum and the device's own
//      validation: the second and last validation), and compared by meaning with the old one.
//
// Nothing throws: bad input, an unsafe configuration, a missing key and a failed write are a
// refusal with its reasons.

#include <optional>
#include <string>
#include <vector>

#include "exo/anthropometry/wearer.hpp"
#include "exo/config/diff.hpp"
#include "exo/config/key_files.hpp"
#include "exo/project/device_export.hpp"

namespace exo::project {

/// What to do when the key pair is not there.
enum class KeyUse {
  LoadOrCreate,  ///< the studio: create the pair on the first export (loadOrCreateKeyPair)
  LoadExisting,  ///< the CLI: the secret key must exist (`exostudio-cli keygen` makes it)
};

struct ExportRequest {
  ExportInputs inputs;  ///< the device kind's inputs (exportInputsFromPreset, then edited)
  Wearer wearer;
  RailSetting rail;
  bool spring_limit_given = false;  ///< limits.max_spring_extension_m was set by hand
  std::string studio_version;       ///< recorded in the file
  std::string path;                 ///< the device file to write
  config::KeyPaths keys;            ///< the signing pair (config::keyPathsIn)
  KeyUse key_use = KeyUse::LoadOrCreate;
};

/// Why nothing was written (None when it was).
enum class ExportRefusal {
  None,
  BadInput,  ///< an input (or the key pair's files) is wrong (reasons: one message; field set)
  Unsafe,    ///< the configuration was refused by validation (reasons: every reason)
  NoKey,     ///< the signing key could not be read or created (reasons: one message)
  Failed,    ///< the file could not be written or does not read back (reasons: one message)
};

struct ExportReport {
  bool written = false;
  ExportRefusal refusal = ExportRefusal::None;
  std::vector<std::string> reasons;  ///< why nothing was written
  std::string field;                 ///< BadInput / NoKey: the input the message is about
  std::optional<config::DeviceKind> device_kind;  ///< once the configuration was built
  std::optional<BuiltConfig> built;               ///< the configuration (and its level table)
  std::string sha256;                             ///< of the canonical body, as read back
  std::string key_id;                             ///< of the key that signed the file
  std::string public_key_path;                    ///< the file to install on the device
  bool key_created = false;                       ///< this export created the key pair
  std::optional<std::string> previous_path;       ///< path + ".previous" when a file was replaced
  std::vector<config::FieldChange> changes;       ///< old -> new by meaning (diffConfigs)
  bool replaced_unreadable = false;               ///< the replaced file was no configuration
};

/// Builds, validates, signs, writes and reads back the device file of `request`. Never throws.
ExportReport exportDevice(const ExportRequest& request);

}  // namespace exo::project
