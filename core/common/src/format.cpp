// Number formatting for messages, tables and drawings. std::to_chars, not snprintf: snprintf
// follows LC_NUMERIC, which Qt sets from the environment, so under a German locale it would write
// "1,5" into an SVG, a PDF or a CSV file (docs/decisions.md D6).
#include "exo/common/format.hpp"

#include <charconv>
#include <cmath>

namespace exo {
namespace {
std::string toChars(double value, std::chars_format format, int precision) {
  char buf[400];  // %.*f of 1e308 needs 309 digits before the point
  const auto r = std::to_chars(buf, buf + sizeof buf, value, format, precision);
  if (r.ec == std::errc{}) return std::string(buf, r.ptr);
  // Only a fixed format of an enormous precision overflows; the shortest exact form always fits.
  const auto shortest = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, shortest.ptr);
}
}  // namespace

std::string formatNumber(double value, int significant) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return toChars(value, std::chars_format::general, significant);
}

std::string formatFixed(double value, int decimals) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::string s = toChars(value, std::chars_format::fixed, decimals);
  if (s[0] == '-' && s.find_first_not_of("0.", 1) == std::string::npos)
    s.erase(0, 1);  // no "-0.00"
  return s;
}

}  // namespace exo
