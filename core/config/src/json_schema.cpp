// The published JSON Schema (draft 2020-12) of the device file, generated from the layout
// (schema_layout.cpp), so the schema and the reader cannot disagree.

#include "exo/config/schema.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "schema_path.hpp"

namespace exo::config {
namespace {

using detail::joinPath;
using nlohmann::json;

json schemaOf(const FieldNode& node) {
  json s;
  if (!node.description.empty()) s["description"] = node.description;
  switch (node.type) {
    case FieldType::Object: {
      s["type"] = "object";
      s["additionalProperties"] = false;
      json props = json::object();
      json required = json::array();
      for (const auto& c : node.children) {
        props[c.key] = schemaOf(c);
        if (c.kinds == kAllKinds && !c.optional) required.push_back(c.key);
      }
      s["properties"] = props;
      s["required"] = required;
      return s;
    }
    case FieldType::Array:
      s["type"] = "array";
      s["minItems"] = node.min_items;
      s["maxItems"] = node.max_items;
      s["items"] = schemaOf(node.children[0]);
      return s;
    case FieldType::Real:
    case FieldType::Integer:
      s["type"] = node.type == FieldType::Real ? "number" : "integer";
      s["minimum"] = node.param.min_value;
      s["maximum"] = node.param.max_value;
      s["x-unit"] = node.param.unit.si;
      if (node.type == FieldType::Real) s["x-display-unit"] = node.param.unit.symbol;
      if (node.settable) s["x-settable"] = true;
      return s;
    case FieldType::String:
      s["type"] = "string";
      switch (node.rule) {
        case StringRule::Enum:
          s["enum"] = node.enum_values;
          break;
        case StringRule::Semver:
          // exo::config::parseVersion's rule (D-BAD-DEV-1): no leading zeros, no tags.
          s["pattern"] = "^(0|[1-9][0-9]{0,3})\\.(0|[1-9][0-9]{0,3})\\.(0|[1-9][0-9]{0,3})$";
          break;
        case StringRule::Identifier:
          s["pattern"] = "^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$";
          break;
        case StringRule::Hex:
          s["pattern"] = "^[0-9a-f]{" + std::to_string(node.hex_length) + "}$";
          break;
      }
      if (node.settable) s["x-settable"] = true;
      return s;
  }
  return s;
}

// The members a device kind carries, as a JSON Schema fragment below `node`: required members,
// forbidden ones (false), and the same rule inside nested objects.
json kindRules(const FieldNode& node, DeviceKind k) {
  json rules = json::object();
  json required = json::array();
  for (const auto& c : node.children) {
    if (c.kinds != kAllKinds && (c.kinds & kindBit(k)) == 0) {
      rules["properties"][c.key] = false;
      continue;
    }
    if (c.kinds != kAllKinds && !c.optional) required.push_back(c.key);
    if (c.type == FieldType::Object) {
      json inner = kindRules(c, k);
      if (!inner.empty()) rules["properties"][c.key] = inner;
    }
  }
  if (!required.empty()) rules["required"] = required;
  return rules;
}

}  // namespace

nlohmann::json generateJsonSchema() {
  json s = schemaOf(fileLayout());
  json out;
  out["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  out["$id"] =
      "https://exostudio.example/schema/device-config-v" + std::to_string(kFormatVersion) + ".json";
  out["title"] =
      "Exo Studio device configuration, format version " + std::to_string(kFormatVersion);
  out["x-generated-by"] =
      "exo::config::generateJsonSchema (core/config/src/schema.cpp); do not edit by hand";
  for (auto it = s.begin(); it != s.end(); ++it) out[it.key()] = it.value();
  // Which members each device kind carries: conditionals on body.device.kind.
  json conditions = json::array();
  for (DeviceKind k :
       {DeviceKind::SemiActive, DeviceKind::PassivePulley, DeviceKind::PassiveSpringCam}) {
    json kind_is;
    kind_is["properties"]["body"]["properties"]["device"]["properties"]["kind"]["const"] =
        toString(k);
    json then;
    then["properties"]["body"] = kindRules(bodyLayout(), k);
    conditions.push_back({{"if", kind_is}, {"then", then}});
  }
  out["allOf"] = conditions;
  return out;
}

}  // namespace exo::config
