#include "exo/config/version.hpp"

#include <algorithm>
#include <vector>

#include "exo/common/check.hpp"
#include "exo/common/parse_number.hpp"

namespace exo::config {
namespace {

bool allDigits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// Why `text` is not a version ("" when it is one).
std::string findVersionProblem(std::string_view text) {
  if (text.empty()) return "it is empty";
  if (const auto tag = text.find_first_of("-+"); tag != std::string_view::npos && tag > 0)
    return "pre-release and build tags (as in 1.0.0-rc1 or 1.0.0+build) are not accepted";
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = text.find('.', start);
    parts.push_back(text.substr(start, dot == std::string_view::npos ? dot : dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  for (const std::string_view p : parts) {
    if (!allDigits(p)) return "each part must be one or more decimal digits";
    if (p.size() > 1 && p[0] == '0') return "a part has a leading zero";
    if (p.size() > kMaxVersionPartDigits)
      return "a part has more than " + std::to_string(kMaxVersionPartDigits) + " digits";
  }
  if (parts.size() != 3)
    return "it has " + std::to_string(parts.size()) + " part" + (parts.size() == 1 ? "" : "s") +
           ", not 3";
  return {};
}

}  // namespace

std::string versionRuleText() {
  return "major.minor.patch (e.g. 1.2.0): three numbers 0 to 9999 without leading zeros, "
         "no spaces and no pre-release or build tag";
}

std::optional<Version> parseVersion(std::string_view text) {
  if (!findVersionProblem(text).empty()) return std::nullopt;
  const std::size_t a = text.find('.'), b = text.find('.', a + 1);
  // Digits only and at most 4 of them (checked above): parseInteger cannot fail.
  return Version{*parseInteger(text.substr(0, a)), *parseInteger(text.substr(a + 1, b - a - 1)),
                 *parseInteger(text.substr(b + 1))};
}

Version parseVersionOrThrow(std::string_view text, const std::string& field) {
  if (auto v = parseVersion(text)) return *v;
  throw InputError(field, field + " = " + quoteExcerpt(text) + " is not accepted (" +
                              findVersionProblem(text) + "): expected a version " +
                              versionRuleText());
}

std::string toString(const Version& v) {
  return std::to_string(v.major) + "." + std::to_string(v.minor) + "." + std::to_string(v.patch);
}

}  // namespace exo::config
