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
  return {meta.label, meta.unit.toDisplay(meta.min_value), meta.unit.toDisplay(meta.max_value),
          meta.unit.symbol, ""};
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

CLI::Option* addNumberOption(CLI::App* cmd, const std::string& flag, double& target,
                             const NumberRange& range, const std::string& help) {
  return cmd
      ->add_option_function<std::string>(
          flag,
          [&target, flag, range](const std::string& s) { target = parseNumberIn(flag, s, range); },
          helpWithRange(help, range))
      ->type_name("NUMBER")
      ->default_str(formatNumber(target));
}

CLI::Option* addNumberOption(CLI::App* cmd, const std::string& flag, std::optional<double>& target,
                             const NumberRange& range, const std::string& help) {
  return cmd
      ->add_option_function<std::string>(
          flag,
          [&target, flag, range](const std::string& s) { target = parseNumberIn(flag, s, range); },
          helpWithRange(help, range))
      ->type_name("NUMBER");
}

CLI::Option* addIntegerOption(CLI::App* cmd, const std::string& flag, int& target,
                              const NumberRange& range, const std::string& help) {
  return cmd
      ->add_option_function<std::string>(
          flag,
          [&target, flag, range](const std::string& s) {
            target = static_cast<int>(parseIntegerIn(flag, s, range));
          },
          helpWithRange(help, range))
      ->type_name("INT")
      ->default_str(std::to_string(target));
}

CLI::Option* addIntegerOption(CLI::App* cmd, const std::string& flag, std::optional<int>& target,
                              const NumberRange& range, const std::string& help) {
  return cmd
      ->add_option_function<std::string>(
          flag,
          [&target, flag, range](const std::string& s) {
            target = static_cast<int>(parseIntegerIn(flag, s, range));
          },
          helpWithRange(help, range))
      ->type_name("INT");
}

CLI::Option* addNumberListOption(CLI::App* cmd, const std::string& flag,
                                 std::vector<double>& target, const NumberRange& range,
                                 const std::string& help) {
  return cmd
      ->add_option_function<std::vector<std::string>>(
          flag,
          [&target, flag, range](const std::vector<std::string>& items) {
            target.clear();
            if (items.empty()) parseNumberIn(flag, "", range);  // "--points ''": refused as ''
            for (const auto& s : items) target.push_back(parseNumberIn(flag, s, range));
          },
          helpWithRange(help, range))
      ->type_name("NUMBER,...")
      ->delimiter(',');
}

CLI::Option* addIntegerListOption(CLI::App* cmd, const std::string& flag, std::vector<int>& target,
                                  const NumberRange& range, const std::string& help) {
  return cmd
      ->add_option_function<std::vector<std::string>>(
          flag,
          [&target, flag, range](const std::vector<std::string>& items) {
            target.clear();
            if (items.empty()) parseIntegerIn(flag, "", range);  // "--ids ''": refused as ''
            for (const auto& s : items)
              target.push_back(static_cast<int>(parseIntegerIn(flag, s, range)));
          },
          helpWithRange(help, range))
      ->type_name("INT,...")
      ->delimiter(',');
}

}  // namespace exo::cli
