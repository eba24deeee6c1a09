#pragma once
// A diff of two configuration files by meaning (docs/decisions.md D-CONFIG-8): both are
// read and migrated to the current version, then compared field by field with their units;
// levels are matched by their level number. What an engineer checks before overwriting the file
// on the device.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exo/config/config_file.hpp"

namespace exo::config {

struct FieldChange {
  enum class Kind { Changed, Added, Removed };
  Kind kind = Kind::Changed;
  std::string path;          ///< e.g. "levels[level=2].peak_torque_Nm", "levels[level=3]"
  nlohmann::json old_value;  ///< SI as stored (null when added)
  nlohmann::json new_value;  ///< SI as stored (null when removed)
  std::string unit;          ///< SI unit of the field ("" for text)
  std::string text;          ///< one line for people, in display units: "6.3 -> 6.5 N m (+0.2)"
};

struct ConfigDiff {
  std::vector<FieldChange> changes;  ///< body changes, in path order
  bool same_body = false;            ///< meaning identical (after migration)
  bool signature_changed = false;    ///< signature, key or checksum text differ
  bool version_changed = false;      ///< stored format versions differ (e.g. 1 vs 2)
  /// Only the signature (or signing key) differs: the body means the same.
  bool signatureOnly() const { return same_body && signature_changed && !version_changed; }
};

/// The diff from `a` (old, e.g. the file on the device) to `b` (new). Both must have a
/// readable body (ReadResult::body non-null); InputError otherwise.
ConfigDiff diffConfigs(const ReadResult& a, const ReadResult& b);

/// Reads a file for diffing: signature not checked (a key may be given), no validation.
ReadResult readForDiff(const std::string& path, const PublicKey* key = nullptr);

}  // namespace exo::config
