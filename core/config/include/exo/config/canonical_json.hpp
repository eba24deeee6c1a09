#pragma once
// Canonical JSON (docs/decisions.md D-CONFIG-2). One byte sequence per value, so that files
// diff cleanly and a checksum over the body is reproducible on any machine:
//  - object keys sorted by their UTF-8 bytes (nlohmann's std::map order);
//  - numbers: integers as integers; reals with 9 significant digits ("%.9g"), "-0" written as
//    "0", NaN and infinities refused; strings escaped as nlohmann::json::dump does (UTF-8 kept);
//  - compact form (for the checksum and the signature): no whitespace at all;
//  - file form: two-space indentation, one member or element per line, "key": value with one
//    space after the colon, empty containers as {} and [], a final newline.
// Nesting deeper than kMaxCanonicalDepth is refused, so hostile input cannot exhaust the stack.

#include <nlohmann/json.hpp>
#include <string>

namespace exo::config {

inline constexpr int kMaxCanonicalDepth = 32;

/// The compact canonical text of `value`. Throws std::invalid_argument for a non-finite number,
/// invalid UTF-8 or nesting deeper than kMaxCanonicalDepth.
std::string canonicalCompact(const nlohmann::json& value);

/// The canonical file text of `value` (indented, final newline). Same errors as canonicalCompact.
std::string canonicalPretty(const nlohmann::json& value);

/// A real number as canonical JSON text ("%.9g", no "-0"). Throws for NaN and infinities.
std::string canonicalNumber(double value);

/// `value` rounded to what its canonical text reads back as (so a value built in memory equals
/// the value the device reads).
double canonicalRound(double value);

}  // namespace exo::config
