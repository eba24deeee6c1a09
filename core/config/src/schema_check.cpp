// The reader's structural check of a device file body against the layout (schema_layout.cpp):
// types, required and forbidden members per device kind, ranges, string rules.

#include "exo/config/schema.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/config/version.hpp"
#include "schema_path.hpp"

namespace exo::config {
namespace {

using detail::joinPath;
using nlohmann::json;

bool isHex(const std::string& s, std::size_t len) {
  return s.size() == len && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

bool isIdentifier(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    const bool alnum = (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
    if (!alnum && (i == 0 || (c != '.' && c != '_' && c != '-'))) return false;
  }
  return true;
}

std::string describeValue(const json& v) {
  try {
    const std::string s = v.dump();
    return s.size() > 40 ? s.substr(0, 40) + "..." : s;
  } catch (const std::exception&) {
    return "(invalid text)";
  }
}

void check(const FieldNode& node, const json& v, const std::string& path, unsigned kind,
           std::vector<std::string>& out) {
  switch (node.type) {
    case FieldType::Object: {
      if (!v.is_object()) {
        out.push_back(path + ": expected an object, got " + describeValue(v));
        return;
      }
      for (const auto& c : node.children) {
        const bool used = (c.kinds & kind) != 0 || (kind == 0 && c.kinds == kAllKinds);
        const bool known = kind != 0 || c.kinds == kAllKinds;
        const std::string p = joinPath(path, c.key);
        if (!v.contains(c.key)) {
          if (used && !c.optional) out.push_back(p + ": missing");
          continue;
        }
        if (!used && known) {
          out.push_back(p + ": not used by this device kind");
          continue;
        }
        if (used) check(c, v.at(c.key), p, kind, out);
      }
      for (auto it = v.begin(); it != v.end(); ++it) {
        const bool listed = std::any_of(node.children.begin(), node.children.end(),
                                        [&](const FieldNode& c) { return c.key == it.key(); });
        if (!listed)
          out.push_back(joinPath(path, describeValue(json(it.key()))) + ": unknown field");
      }
      return;
    }
    case FieldType::Array: {
      if (!v.is_array()) {
        out.push_back(path + ": expected an array, got " + describeValue(v));
        return;
      }
      if (v.size() < node.min_items || v.size() > node.max_items) {
        out.push_back(
            path + ": expected " + std::to_string(node.min_items) +
            (node.min_items == node.max_items ? "" : " to " + std::to_string(node.max_items)) +
            " items, got " + std::to_string(v.size()));
      }
      for (std::size_t i = 0; i < v.size() && i < node.max_items; ++i)
        check(node.children[0], v[i], path + "[" + std::to_string(i) + "]", kind, out);
      return;
    }
    case FieldType::Real:
    case FieldType::Integer: {
      const bool is_int = v.is_number_integer();
      if (!v.is_number() || (node.type == FieldType::Integer && !is_int)) {
        out.push_back(path + ": expected " +
                      (node.type == FieldType::Integer ? "an integer" : "a number") + " in " +
                      (node.param.unit.si.empty() ? "(no unit)" : node.param.unit.si) + ", got " +
                      describeValue(v));
        return;
      }
      double x = v.get<double>();
      // Reals are stored with 9 significant digits (D-CONFIG-2): a bound like 170 deg in rad
      // reads back up to 5e-10 relative away, so allow 1e-8 relative at the bounds.
      const double tol =
          1e-8 * std::max(std::fabs(node.param.min_value), std::fabs(node.param.max_value));
      if (node.type == FieldType::Real && std::isfinite(x)) {
        if (x < node.param.min_value && x >= node.param.min_value - tol) x = node.param.min_value;
        if (x > node.param.max_value && x <= node.param.max_value + tol) x = node.param.max_value;
      }
      try {
        requireInRange(node.param.label, path, node.param.unit.toDisplay(x),
                       node.param.unit.toDisplay(node.param.min_value),
                       node.param.unit.toDisplay(node.param.max_value), node.param.unit.symbol);
      } catch (const InputError& e) {
        out.push_back(e.what());
      }
      return;
    }
    case FieldType::String: {
      if (!v.is_string()) {
        out.push_back(path + ": expected a string, got " + describeValue(v));
        return;
      }
      const std::string& s = v.get_ref<const std::string&>();
      bool ok = false;
      std::string expected;
      switch (node.rule) {
        case StringRule::Enum:
          ok = std::find(node.enum_values.begin(), node.enum_values.end(), s) !=
               node.enum_values.end();
          expected = "one of";
          for (const auto& e : node.enum_values) expected += " \"" + e + "\"";
          break;
        case StringRule::Semver:
          ok = parseVersion(s).has_value();  // the one strict parser (D-BAD-DEV-1)
          expected = "a version " + versionRuleText();
          break;
        case StringRule::Identifier:
          ok = isIdentifier(s);
          expected = "1-64 characters A-Z a-z 0-9 . _ - starting with a letter or digit";
          break;
        case StringRule::Hex:
          ok = isHex(s, node.hex_length);
          expected = std::to_string(node.hex_length) + " lower-case hex digits";
          break;
      }
      if (!ok)
        out.push_back(path + " = " + describeValue(v) + " is not accepted: expected " + expected);
      return;
    }
  }
}

}  // namespace

std::vector<std::string> validateBodyStructure(const nlohmann::json& body) {
  std::vector<std::string> out;
  unsigned kind = 0;
  if (body.is_object() && body.contains("device") && body["device"].is_object() &&
      body["device"].contains("kind") && body["device"]["kind"].is_string()) {
    try {
      kind = kindBit(parseDeviceKind(body["device"]["kind"].get<std::string>()));
    } catch (const InputError&) {
      kind = 0;
    }
  }
  check(bodyLayout(), body, "", kind, out);
  return out;
}

}  // namespace exo::config
