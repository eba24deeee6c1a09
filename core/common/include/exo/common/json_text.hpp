#pragma once
// The one way core/ turns JSON text into a value (presets, projects; the device file reader has
// its own envelope checks on top): the nesting depth is checked before the parser runs, and a
// text that is not JSON gets a message for people. The message's first line says what is wrong
// in plain words ("the file is cut off at line 19"); the lines after it are the details (the
// parser's own text), which a dialog may fold away. docs/decisions.md D-BAD-JSON-1.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace exo {

/// No file the project reads nests arrays or objects deeper than this (a project needs 4).
inline constexpr int kMaxJsonDepth = 64;

/// Where the nesting of `text` first goes deeper than `limit` (1-based line), or 0 when it never
/// does. Strings are skipped; the scan is linear and stops at the first excess.
std::size_t findJsonNestingExcess(std::string_view text, int limit = kMaxJsonDepth);

/// Parses `text`, or throws InputError(field) whose message begins with `source` and says why
/// (empty, nested too deep, cut off, not JSON at line L column C, a number too large), then on
/// the next line the parser's details. `kind` names what the file should be ("preset").
nlohmann::json parseJsonText(std::string_view text, const std::string& source,
                             const std::string& field, const std::string& kind);

/// A JSON value as a short phrase for messages: "the string 'abc'", "an array", "an object",
/// "true", "null", "the number 3" (strings cut to an excerpt; never the whole of a large value).
std::string describeJsonValue(const nlohmann::json& value);

}  // namespace exo
