#include "number_flags.hpp"

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/parse_number.hpp"

namespace exo::cli {

namespace {

// The field of the InputError: the flag without its dashes ("--height" -> "height"), the key of
// a "--set KEY".
std::string fieldOf(const std::string& name) {
  if (name.rfind("--set ", 0) == 0) return name.substr(6);
  const auto start = name.find_first_not_of('-');
  return start == std::string::npos ? name : name.substr(start);
}

[[noreturn]] void refuse(const std::string& name, std::string_view text, const NumberRange& range,
                         const char* expected) {
  throw InputError(fieldOf(name), range.label + " (" + name + ") = " + quoteExcerpt(text) +
                                      " is not accepted: expected " + expected + " " +
                                      rangeText(range));
}

std::string helpWithRange(const std::string& help, const NumberRange& range) {
  return help + "; " + rangeText(range);
}

}  // namespace

NumberRange rangeOf(const ParamMeta& meta) {
  return {meta.label, displayMin(meta), displayMax(meta), meta.unit.symbol, ""};
}

NumberRange siRangeOf(const ParamMeta& meta) {
  return {meta.label, meta.min_value, meta.max_value, meta.unit.si, ""};
}

std::string rangeText(const NumberRange& range) {
  std::string s = "from " + formatNumber(range.lo) + " to " + formatNumber(range.hi);
  if (!range.unit.empty()) s += " " + range.unit;
  return s + range.note;
}

double parseNumberIn(const std::string& name, std::string_view text, const NumberRange& range) {
  const std::optional<double> v = parseNumber(text);
  if (!v) refuse(name, text, range, "a decimal number");
  if (!(*v >= range.lo && *v <= range.hi)) refuse(name, text, range, "a value");
  return *v;
}

std::int64_t parseIntegerIn(const std::string& name, std::string_view text,
                            const NumberRange& range) {
  const std::optional<std::int64_t> v = parseInteger(text);
  if (!v) refuse(name, text, range, "a whole decimal number");
  const auto x = static_cast<double>(*v);
  if (!(x >= range.lo && x <= range.hi)) refuse(name, text, range, "a whole number");
  return *v;
}

namespace {
// One scalar option read as text and converted by `parse` (plain or optional target alike).
template <class T, class Parse>
CLI::Option* addParsedOption(CLI::App* cmd, const std::string& flag, T& target,
                             const NumberRange& range, const std::string& help,
                             const char* type_name, Parse parse) {
  return cmd
      ->add_option_function<std::string>(
          flag,
          [&target, flag, range, parse](const std::string& s) { target = parse(flag, s, range); },
          helpWithRange(help, range))
      ->type_name(type_name);
}

int parseIntIn(const std::string& flag, const std::string& s, const NumberRange& range) {
  return static_cast<int>(parseIntegerIn(flag, s, range));
}
double parseDoubleIn(const std::string& flag, const std::string& s, const NumberRange& range) {
  return parseNumberIn(flag, s, range);
}
}  // namespace

CLI::Option* addNumberOption(CLI::App* cmd, const std::string& flag, double& target,
                             const NumberRange& range, const std::string& help) {
  return addParsedOption(cmd, flag, target, range, help, "NUMBER", parseDoubleIn)
      ->default_str(formatNumber(target));
}

CLI::Option* addNumberOption(CLI::App* cmd, const std::string& flag, std::optional<double>& target,
                             const NumberRange& range, const std::string& help) {
  return addParsedOption(cmd, flag, target, range, help, "NUMBER", parseDoubleIn);
}

CLI::Option* addIntegerOption(CLI::App* cmd, const std::string& flag, int& target,
                              const NumberRange& range, const std::string& help) {
  return addParsedOption(cmd, flag, target, range, help, "INT", parseIntIn)
      ->default_str(std::to_string(target));
}

CLI::Option* addIntegerOption(CLI::App* cmd, const std::string& flag, std::optional<int>& target,
                              const NumberRange& range, const std::string& help) {
  return addParsedOption(cmd, flag, target, range, help, "INT", parseIntIn);
}

namespace {
// A comma-separated list read as text, each item converted by `parse`; "" is refused as ''.
template <class T, class Parse>
CLI::Option* addParsedListOption(CLI::App* cmd, const std::string& flag, std::vector<T>& target,
                                 const NumberRange& range, const std::string& help,
                                 const char* type_name, Parse parse) {
  return cmd
      ->add_option_function<std::vector<std::string>>(
          flag,
          [&target, flag, range, parse](const std::vector<std::string>& items) {
            target.clear();
            if (items.empty()) parse(flag, "", range);  // "--points ''": refused as ''
            for (const auto& s : items) target.push_back(parse(flag, s, range));
          },
          helpWithRange(help, range))
      ->type_name(type_name)
      ->delimiter(',');
}
}  // namespace

CLI::Option* addNumberListOption(CLI::App* cmd, const std::string& flag,
                                 std::vector<double>& target, const NumberRange& range,
                                 const std::string& help) {
  return addParsedListOption(cmd, flag, target, range, help, "NUMBER,...", parseDoubleIn);
}

CLI::Option* addIntegerListOption(CLI::App* cmd, const std::string& flag, std::vector<int>& target,
                                  const NumberRange& range, const std::string& help) {
  return addParsedListOption(cmd, flag, target, range, help, "INT,...", parseIntIn);
}

}  // namespace exo::cli
