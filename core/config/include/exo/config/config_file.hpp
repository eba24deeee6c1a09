#pragma once
// Writing and reading signed device files (SPEC 7; docs/decisions.md D-CONFIG-2, -3, -6).
//
// A file is the canonical text (canonical_json.hpp) of
//   {"body": {...}, "format": "exostudio-device-config", "sha256": "<hex>",
//    "signature": {"algorithm": "ed25519", "key_id": "<hex>", "value": "<hex>"}}
// sha256 and the signature are both over the compact canonical text of "body". The reader
// checks, in this order, and stops at the first failure with its own status (= the exit code
// of exostudio-device-check): size and JSON syntax, the envelope, the format version, the
// checksum, the canonical form of the whole file, the signature, then migrates, checks the
// structure and validates. It never throws and never crashes (fuzzed: tests/fuzz).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "exo/config/crypto.hpp"
#include "exo/config/device_config.hpp"
#include "exo/config/version.hpp"

namespace exo::config {

/// Outcome of reading a file. The values are exostudio-device-check's exit codes.
enum class ReadStatus : int {
  Ok = 0,
  Unreadable = 3,             ///< the file cannot be read (missing, permissions)
  Truncated = 4,              ///< the text ends early (empty, cut JSON, missing tail)
  Malformed = 5,              ///< not JSON, not a device file, or not in canonical form
  WrongVersion = 6,           ///< format_version missing or not one this reader migrates
  ChecksumMismatch = 7,       ///< body does not match sha256: corrupted or edited
  Unsigned = 8,               ///< no signature
  BadSignature = 9,           ///< signature invalid, or made with another key
  InvalidContent = 10,        ///< fields missing, of the wrong type or out of range
  Unsafe = 11,                ///< valid structure but violates physical or safety limits
  FirmwareIncompatible = 12,  ///< the device's firmware is outside the file's range
};
std::string toString(ReadStatus status);  ///< "ok", "truncated", ... (machine names)

/// Largest file the reader accepts (bytes).
inline constexpr std::size_t kMaxFileBytes = 1u << 20;

struct ReadOptions {
  const PublicKey* public_key = nullptr;  ///< nullptr: signature not checked (studio-side diff)
  /// Checked against the file's range when set (parse it with parseVersionOrThrow: a malformed
  /// version is the caller's bad input, not a property of the file).
  std::optional<Version> firmware_version;
  bool validate = true;  ///< run validateConfig()
};

struct ReadResult {
  ReadStatus status = ReadStatus::Malformed;
  std::vector<std::string> messages;  ///< why it was refused (every reason for 10 and 11)
  int file_version = 0;               ///< format_version as stored
  std::vector<std::string> migration_steps;
  std::string sha256;  ///< as stored (when the envelope was readable)
  std::string key_id;  ///< of the signature, empty when unsigned
  bool signed_file = false;
  bool signature_checked = false;      ///< true when a key was given and the signature verified
  nlohmann::json body;                 ///< migrated body (when structurally readable)
  std::optional<DeviceConfig> config;  ///< set when status is Ok, Unsafe or FirmwareIncompatible
  bool ok() const { return status == ReadStatus::Ok; }
};

/// The file text of a body: sha256 and, with `secret`, the signature. `body` is written as
/// given (tests use this to make files of other versions).
std::string encodeBodyFile(const nlohmann::json& body, const SecretKey* secret);

/// The file text of `config`, signed with `secret` (nullptr = unsigned).
std::string encodeConfigFile(const DeviceConfig& config, const SecretKey* secret);

/// Validates `config` (UnsafeConfigError with every reason), then writes its signed file to
/// `path` atomically (exo::writeFileAtomic). std::runtime_error when it cannot be written.
void exportConfigFile(const std::string& path, const DeviceConfig& config, const SecretKey& secret);

/// Reads a file's text. Never throws.
ReadResult readConfigText(std::string_view text, const ReadOptions& options);

/// Reads the file at `path` (Unreadable when it cannot be read). Never throws.
ReadResult readConfigFile(const std::string& path, const ReadOptions& options);

}  // namespace exo::config
