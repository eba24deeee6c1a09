#pragma once
// DeviceConfig <-> JSON body, and migration of older bodies to the current format version
// (docs/decisions.md D-CONFIG-1):
//   version 1: motor targets as motor-shaft turns ("motor_target_turns", a real); the encoder
//              resolution was not stored (1024 counts per turn was implied).
//   version 2: motor targets as encoder counts ("motor_target_counts", an integer) and
//              mechanism.encoder_counts_per_turn stored.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exo/config/device_config.hpp"

namespace exo::config {

/// The JSON body of `config` (current version layout).
nlohmann::json toBody(const DeviceConfig& config);

/// The config of a body that passed validateBodyStructure(). Throws InputError listing every
/// structural problem otherwise.
DeviceConfig fromBody(const nlohmann::json& body);

/// `config` with every real rounded to what its canonical text reads back as, so that a config
/// built in memory compares equal to the one read from its file.
DeviceConfig canonicalized(const DeviceConfig& config);

/// Encoder resolution implied by version-1 files: they were written for HIT-SASE's drive, whose
/// EPOS4 counts 4096 quadrature counts per motor turn (docs/decisions.md D-CONFIG-12).
inline constexpr std::int64_t kVersion1CountsPerTurn = kCountsPerMotorTurn;

struct Migration {
  nlohmann::json body;  ///< in the current layout
  int from_version = kFormatVersion;
  std::vector<std::string> steps;  ///< what was changed, one line per step
};

/// The body's format_version, or 0 when it has none that is an integer.
int bodyVersion(const nlohmann::json& body);

/// The body's format_version for a message: its JSON text ("4294967298", "-1"), "missing", or
/// "not an integer ('\"2\"')".
std::string describeFormatVersion(const nlohmann::json& body);

/// Every field of `body` that belongs to another format version than its format_version says
/// (docs/decisions.md D-BAD-DEV-2): a version-1 body with motor_target_counts or
/// mechanism.encoder_counts_per_turn, a version-2 body with motor_target_turns. Each names the
/// path and what that version stores instead. Empty when they agree (or the version is unknown).
std::vector<std::string> findVersionMismatches(const nlohmann::json& body);

/// Migrates a body of version kOldestFormatVersion..kFormatVersion to the current layout. Fields
/// a migration needs but that are missing or of the wrong type are left for the structural
/// check to report. Throws InputError for another version and for a body whose fields belong to
/// another version (findVersionMismatches).
Migration migrateBody(nlohmann::json body);

}  // namespace exo::config
