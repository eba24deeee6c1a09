#include "exo/config/canonical_json.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace exo::config {
namespace {

using nlohmann::json;

void write(const json& v, bool pretty, int depth, std::string& out) {
  if (depth > kMaxCanonicalDepth)
    throw std::invalid_argument("JSON nesting deeper than " + std::to_string(kMaxCanonicalDepth));
  const std::string indent =
      pretty ? std::string(2 * static_cast<std::size_t>(depth + 1), ' ') : "";
  const std::string close_indent =
      pretty ? std::string(2 * static_cast<std::size_t>(depth), ' ') : "";
  switch (v.type()) {
    case json::value_t::object: {
      if (v.empty()) {
        out += "{}";
        return;
      }
      out += pretty ? "{\n" : "{";
      bool first = true;
      for (auto it = v.begin(); it != v.end(); ++it) {  // std::map: sorted keys
        if (!first) out += pretty ? ",\n" : ",";
        first = false;
        out += indent;
        out += json(it.key()).dump();
        out += pretty ? ": " : ":";
        write(it.value(), pretty, depth + 1, out);
      }
      out += pretty ? "\n" + close_indent + "}" : "}";
      return;
    }
    case json::value_t::array: {
      if (v.empty()) {
        out += "[]";
        return;
      }
      out += pretty ? "[\n" : "[";
      bool first = true;
      for (const auto& e : v) {
        if (!first) out += pretty ? ",\n" : ",";
        first = false;
        out += indent;
        write(e, pretty, depth + 1, out);
      }
      out += pretty ? "\n" + close_indent + "]" : "]";
      return;
    }
    case json::value_t::number_float:
      out += canonicalNumber(v.get<double>());
      return;
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::boolean:
    case json::value_t::null:
      out += v.dump();
      return;
    case json::value_t::string:
      out += v.dump();  // throws type_error 316 on invalid UTF-8
      return;
    case json::value_t::binary:
    case json::value_t::discarded:
      break;
  }
  throw std::invalid_argument("JSON value of a kind that has no canonical form");
}

std::string writeTop(const json& v, bool pretty) {
  std::string out;
  try {
    write(v, pretty, 0, out);
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("JSON value has no canonical form: ") + e.what());
  }
  if (pretty) out += '\n';
  return out;
}

}  // namespace

std::string canonicalNumber(double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("non-finite number in a device file");
  // std::to_chars is locale-independent (snprintf would write "6,3" once Qt has called
  // setlocale); general format with precision 9 is the same text as "%.9g".
  char buf[40];
  const auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 9);
  std::string s(buf, res.ptr);
  if (s == "-0") s = "0";
  return s;
}

double canonicalRound(double value) {
  const std::string s = canonicalNumber(value);
  double out = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), out);
  return out;
}

std::string canonicalCompact(const nlohmann::json& value) {
  return writeTop(value, false);
}
std::string canonicalPretty(const nlohmann::json& value) {
  return writeTop(value, true);
}

}  // namespace exo::config
