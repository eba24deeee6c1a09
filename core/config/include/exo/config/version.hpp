#pragma once
// Firmware and studio versions: the one strict parser for every version a device file or the
// device checker takes (device.firmware_min_version, firmware_max_version, studio_version and
// `--firmware`). Semantic Versioning 2.0.0's core version MAJOR.MINOR.PATCH: three decimal
// numbers without leading zeros, nothing before, between or after them. Pre-release and build
// tags ("1.0.0-rc1", "1.0.0+b7") are refused, not ordered (docs/decisions.md D-BAD-DEV-1).

#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace exo::config {

/// A release version. Ordered as Semantic Versioning orders core versions: major, then minor,
/// then patch, numerically.
struct Version {
  std::int64_t major = 0;
  std::int64_t minor = 0;
  std::int64_t patch = 0;
  auto operator<=>(const Version&) const = default;
};

/// Largest number of digits of one part (the file format's limit: 0 to 9999).
inline constexpr std::size_t kMaxVersionPartDigits = 4;

/// What a version must look like, for messages: "major.minor.patch (e.g. 1.2.0) ...".
std::string versionRuleText();

/// `text` as a version, or nullopt when it is not exactly major.minor.patch.
std::optional<Version> parseVersion(std::string_view text);

/// parseVersion, or InputError(field) "<field> = '<text>' is not accepted: expected ..." naming
/// what is wrong (a pre-release tag, a missing part, ...).
Version parseVersionOrThrow(std::string_view text, const std::string& field);

/// "1.2.0".
std::string toString(const Version& version);

}  // namespace exo::config
