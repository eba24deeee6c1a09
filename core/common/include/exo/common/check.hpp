#pragma once
// The one input-checking helper of core/. A bad value fails loudly with the field's name, the
// value given and the accepted range, e.g.
//   "stature (height_m) = nan m is not accepted: expected a finite value from 1.2 to 2.3 m".
// Callers at the edge (CLI, panels) show InputError::what() unchanged.

#include <stdexcept>
#include <string>
#include <string_view>

namespace exo {

/// A rejected input. field() is the machine name of the offending input (e.g. "height_m").
class InputError : public std::invalid_argument {
 public:
  InputError(std::string field, const std::string& message);
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Throws InputError unless lo <= value <= hi and value is finite. `label` is human-readable,
/// `key` the machine name; value, lo and hi are printed as given (already in `unit`).
void requireInRange(std::string_view label, std::string_view key, double value, double lo,
                    double hi, std::string_view unit);

/// Throws InputError unless value is finite and strictly positive.
void requirePositive(std::string_view label, std::string_view key, double value,
                     std::string_view unit);

}  // namespace exo
