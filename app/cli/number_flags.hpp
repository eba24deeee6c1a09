#pragma once
// The one way a command takes a number on the command line (issue 9). CLI11 would convert the
// text itself (strtoll with base 0: "010" is 8, "0x10" is 16, "" is 0; "Could not convert" for
// "abc" without the range); instead every numeric option is registered as text and converted by
// exo::parseNumber / exo::parseInteger (decimal only) in its callback, then checked against the
// flag's range, so a bad value always gives one message that names the flag, quotes the value as
// typed and states the accepted range:
//   "Stature (--height) = 'abc' is not accepted: expected a decimal number from 1.2 to 2.3 m"
//   "Stature (--height) = '1e308' is not accepted: expected a value from 1.2 to 2.3 m"
// The range comes from the parameter's metadata (rangeOf) wherever one exists; a flag without
// metadata states its range once, at its registration (docs/decisions.md D-BAD-CLI-1, -2).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "exo/common/param.hpp"

namespace exo::cli {

/// The accepted values of one command-line number, in the unit the flag takes.
struct NumberRange {
  std::string label;  ///< human name, e.g. "Stature"
  double lo = 0.0;
  double hi = 0.0;
  std::string unit;  ///< e.g. "m", "deg"; empty for a count
  std::string note;  ///< appended to the range, e.g. " and below the dictionary's size"
};

/// The metadata's range in its display unit (what --height, --set of a preset take).
NumberRange rangeOf(const ParamMeta& meta);

/// The metadata's range in SI (what preview --set and export --set take).
NumberRange siRangeOf(const ParamMeta& meta);

/// "from 1.2 to 2.3 m": the range as the messages and the help state it.
std::string rangeText(const NumberRange& range);

/// `text` as a decimal number within `range`, or InputError(name) naming `name` (the flag, or
/// "--set KEY"), quoting the text and stating the range.
double parseNumberIn(const std::string& name, std::string_view text, const NumberRange& range);

/// As parseNumberIn for a whole decimal number ("010" is ten, "1.5" and "0x10" are refused).
std::int64_t parseIntegerIn(const std::string& name, std::string_view text,
                            const NumberRange& range);

/// Registers `flag` (e.g. "--height") as text converted by parseNumberIn into `target`. The help
/// gets the range appended; a plain target shows its initial value as the default.
CLI::Option* addNumberOption(CLI::App* cmd, const std::string& flag, double& target,
                             const NumberRange& range, const std::string& help);
CLI::Option* addNumberOption(CLI::App* cmd, const std::string& flag, std::optional<double>& target,
                             const NumberRange& range, const std::string& help);
CLI::Option* addIntegerOption(CLI::App* cmd, const std::string& flag, int& target,
                              const NumberRange& range, const std::string& help);
CLI::Option* addIntegerOption(CLI::App* cmd, const std::string& flag, std::optional<int>& target,
                              const NumberRange& range, const std::string& help);
/// A comma-separated list (--points 1,2,3): each element through parseNumberIn / parseIntegerIn.
CLI::Option* addNumberListOption(CLI::App* cmd, const std::string& flag,
                                 std::vector<double>& target, const NumberRange& range,
                                 const std::string& help);
CLI::Option* addIntegerListOption(CLI::App* cmd, const std::string& flag, std::vector<int>& target,
                                  const NumberRange& range, const std::string& help);

/// A shoulder flexion flag (--task-deg, --angle-deg): the torque models' domain, 0 to 180 deg.
inline NumberRange flexionRange(const std::string& label) {
  return {label, 0.0, 180.0, "deg", ""};
}

/// --step-deg of `load` and `curve` (no metadata: a flag of the commands, not a model input).
inline NumberRange curveStepRange() {
  return {"Angle step", 0.01, 45.0, "deg", ""};
}

}  // namespace exo::cli
