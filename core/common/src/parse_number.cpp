#include "exo/common/parse_number.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

#include "exo/common/check.hpp"

namespace exo {

std::optional<double> parseNumber(std::string_view s) {
  // One optional sign, then a digit or a point: from_chars would also take "inf" and "nan".
  const std::size_t mantissa = !s.empty() && (s.front() == '+' || s.front() == '-') ? 1 : 0;
  if (s.size() <= mantissa ||
      !(std::isdigit(static_cast<unsigned char>(s[mantissa])) || s[mantissa] == '.'))
    return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parseInteger(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  std::int64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v, 10);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

double parseNumberOrThrow(std::string_view text, const std::string& field,
                          const std::string& what) {
  if (const auto v = parseNumber(text)) return *v;
  throw InputError(field, what + " = " + quoteExcerpt(text) +
                              " is not accepted: expected a finite decimal number");
}

}  // namespace exo
