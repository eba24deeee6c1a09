#include "exo/common/check.hpp"

#include <cmath>

#include "exo/common/format.hpp"

namespace exo {

InputError::InputError(std::string field, const std::string& message)
    : std::invalid_argument(message), field_(std::move(field)) {}

namespace {
std::string describe(std::string_view label, std::string_view key, double value,
                     std::string_view unit) {
  std::string s(label);
  s += " (";
  s += key;
  s += ") = ";
  s += formatNumber(value);
  if (!unit.empty()) {
    s += ' ';
    s += unit;
  }
  return s;
}
}  // namespace

void requireInRange(std::string_view label, std::string_view key, double value, double lo,
                    double hi, std::string_view unit) {
  if (std::isfinite(value) && value >= lo && value <= hi) return;
  std::string msg = describe(label, key, value, unit) + " is not accepted: expected ";
  msg += std::isfinite(value) ? "a value" : "a finite value";
  msg += " from " + formatNumber(lo) + " to " + formatNumber(hi);
  if (!unit.empty()) msg += " " + std::string(unit);
  throw InputError(std::string(key), msg);
}

void requirePositive(std::string_view label, std::string_view key, double value,
                     std::string_view unit) {
  if (std::isfinite(value) && value > 0.0) return;
  throw InputError(std::string(key), describe(label, key, value, unit) +
                                         " is not accepted: expected a finite value above 0");
}

}  // namespace exo
