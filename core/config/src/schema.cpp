// The device file layout (D-CONFIG-4). Ranges here are the structural sanity bounds of each
// field; the physical and safety limits that depend on the device and the wearer are checked in
// validate.cpp against the file's own `limits` section.

#include "exo/config/schema.hpp"

#include <algorithm>
#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"

namespace exo::config {
namespace {

using nlohmann::json;

DisplayUnit plain(const std::string& si) { return {si, si, 1.0}; }

FieldNode real(const std::string& key, const std::string& label, DisplayUnit unit, double min_si,
               double max_si, const std::string& description, unsigned kinds = kAllKinds) {
  FieldNode n;
  n.key = key;
  n.type = FieldType::Real;
  n.kinds = kinds;
  n.description = description;
  n.param.key = key;
  n.param.label = label;
  n.param.unit = std::move(unit);
  n.param.min_value = min_si;
  n.param.max_value = max_si;
  n.param.description = description;
  n.param.decimals = 3;
  return n;
}

FieldNode integer(const std::string& key, const std::string& label, double min_v, double max_v,
                  const std::string& description, unsigned kinds = kAllKinds,
                  const std::string& unit = "") {
  FieldNode n = real(key, label, plain(unit), min_v, max_v, description, kinds);
  n.type = FieldType::Integer;
  n.param.decimals = 0;
  return n;
}

FieldNode text(const std::string& key, StringRule rule, const std::string& description,
               std::vector<std::string> values = {}, unsigned kinds = kAllKinds) {
  FieldNode n;
  n.key = key;
  n.type = FieldType::String;
  n.rule = rule;
  n.enum_values = std::move(values);
  n.description = description;
  n.kinds = kinds;
  return n;
}

FieldNode hex(const std::string& key, std::size_t digits, const std::string& description) {
  FieldNode n = text(key, StringRule::Hex, description);
  n.hex_length = digits;
  return n;
}

FieldNode object(const std::string& key, const std::string& description,
                 std::vector<FieldNode> children, unsigned kinds = kAllKinds) {
  FieldNode n;
  n.key = key;
  n.type = FieldType::Object;
  n.description = description;
  n.children = std::move(children);
  n.kinds = kinds;
  return n;
}

FieldNode settable(FieldNode n) {
  n.settable = true;
  return n;
}
FieldNode optional(FieldNode n) {
  n.optional = true;
  return n;
}

std::vector<FieldNode> levelFields(bool free_mode) {
  const DisplayUnit mm = units::millimetre();
  std::vector<FieldNode> f;
  if (!free_mode) {
    f.push_back(integer("level", "Level", 1, 3, "mode-switch position: 1 low, 2 medium, 3 high"));
    f.push_back(text("name", StringRule::Enum, "level name", {"low", "medium", "high"}));
    f.push_back(real("peak_torque_Nm", "Peak assist torque", units::newtonMetre(), 0.0, 100.0,
                     "assist torque at the PATA (N m)"));
  }
  f.push_back(real("nut_travel_m", "Nut travel", mm, -0.5, 0.5,
                   "nut position from the encoder zero (m)"));
  f.push_back(real("spring_extension_m", "Spring extension", mm, -0.5, 0.5,
                   "spring group extension (m); <= 0 means the wire is slack"));
  f.push_back(real("spindle_angle_rad", "Spindle angle", plain("rad"), -2.0 * kPi * 1000.0,
                   2.0 * kPi * 1000.0, "spindle angle from the zero (rad), 2 pi x_n / p"));
  f.push_back(integer("motor_target_counts", "Motor target", -2147483647.0, 2147483647.0,
                      "motor position command (encoder counts)", kAllKinds, "count"));
  return f;
}

FieldNode makeBody() {
  const DisplayUnit mm = units::millimetre(), deg = units::degree(), nm = units::newtonMetre();
  const std::string semver = "major.minor.patch";
  std::vector<FieldNode> body;
  body.push_back(integer("format_version", "Format version", kFormatVersion, kFormatVersion,
                         "version of this layout; older files are migrated on reading"));
  body.push_back(text("studio_version", StringRule::Semver, "Exo Studio version that wrote the file"));
  body.push_back(object("device", "which device the file is for", {
      text("kind", StringRule::Enum, "device kind",
           {"semi_active", "passive_pulley", "passive_spring_cam"}),
      settable(text("model", StringRule::Identifier, "device model, e.g. HIT-SASE")),
      settable(text("serial", StringRule::Identifier, "serial number of the device")),
      settable(text("firmware_min_version", StringRule::Semver, "oldest firmware that may load it (" + semver + ")")),
      settable(text("firmware_max_version", StringRule::Semver, "newest firmware that may load it (" + semver + ")")),
  }));
  body.push_back(object("wearer", "the wearer the assistance is made for", {
      real("height_m", "Stature", units::metre(), 1.2, 2.3, "stature H (m)"),
      real("mass_kg", "Body mass", units::kilogram(), 30.0, 250.0, "body mass M (kg)"),
      text("sex", StringRule::Enum, "sex of the segment table", {"m", "f"}),
      text("segment_table", StringRule::Enum, "anthropometric table", {"winter", "deleva"}),
      real("load_torque_90deg_Nm", "Arm load at 90 deg", nm, 0.0, 200.0,
           "tau_load(90 deg), straight arm, no tool (N m)"),
  }));
  body.push_back(object("limits", "hard limits the device enforces", {
      settable(real("max_assist_torque_Nm", "Maximum assist torque", nm, 0.0, 50.0,
                    "no assist torque may exceed this (N m)")),
      settable(real("max_load_fraction", "Maximum fraction of the arm load", units::percent(), 0.0, 1.0,
                    "assist torque / tau_load(90 deg) at most this")),
      settable(real("max_flexion_rad", "Flexion limit", deg, degToRad(90.0), degToRad(170.0),
                    "shoulder flexion limit (rad), at most the 170 deg safety limit")),
      settable(real("nut_travel_min_m", "Nut travel minimum", mm, -0.5, 0.0,
                    "lowest nut position the screw allows (m)", kSemiActive)),
      settable(real("nut_travel_max_m", "Nut travel maximum", mm, 0.0, 0.5,
                    "highest nut position the screw allows (m)", kSemiActive)),
      settable(real("max_spring_extension_m", "Spring extension maximum", mm, 0.0, 0.5,
                    "longest safe extension of the spring group (m)", kSemiActive)),
  }));
  body.push_back(object("pata", "peak assistive torque angle and rail angle", {
      optional(real("task_angle_rad", "Task angle", deg, 0.0, kPi,
                    "task angle the PATA was chosen for (rad)")),
      real("pata_rad", "PATA", deg, 0.0, kPi, "peak assistive torque angle (rad)"),
      real("beta_rad", "Rail angle beta", deg, degToRad(-30.0), degToRad(30.0), "rail angle (rad)"),
  }, kSemiActive));
  body.push_back(object("mechanism", "constants the device uses to move between levels (from the torque model)", {
      real("spring_stiffness_N_per_m", "Spring stiffness K", units::newtonPerMm(), 1000.0, 100000.0,
           "stiffness of the parallel spring group (N/m)"),
      real("wire_preload_m", "Wire preload l_0", mm, 0.0, 0.05, "extension keeping the wire taut (m)"),
      real("level_step_m", "Level step", mm, 0.001, 0.02, "nut travel between levels (m)"),
      real("screw_pitch_m", "Screw pitch", mm, 1e-4, 0.01, "ball-screw lead (m per spindle turn)"),
      real("gear_ratio", "Gear ratio", units::dimensionless(), 1.0, 2000.0, "motor turns per spindle turn"),
      integer("encoder_counts_per_turn", "Encoder resolution", 1, 65536,
              "encoder counts per motor turn (quadrature)", kAllKinds, "count"),
  }, kSemiActive));
  body.push_back(text("levels_model", StringRule::Identifier, "torque model that computed the levels",
                      {}, kSemiActive));
  FieldNode levels;
  levels.key = "levels";
  levels.type = FieldType::Array;
  levels.kinds = kSemiActive;
  levels.description = "assistance levels 1..3 in order";
  levels.min_items = levels.max_items = 3;
  levels.children.push_back(object("", "one assistance level", levelFields(false)));
  body.push_back(levels);
  body.push_back(object("free_mode", "free mode: wire slack, no assist", levelFields(true), kSemiActive));
  body.push_back(object("controller", "motor position loop (error in rad of the motor shaft, output in A)", {
      settable(real("control_rate_Hz", "Control rate", plain("Hz"), 100.0, 20000.0, "loop rate (Hz)")),
      settable(real("kp_A_per_rad", "Proportional gain", plain("A/rad"), 0.0, 100.0, "P gain")),
      settable(real("ki_A_per_rad_s", "Integral gain", plain("A/(rad s)"), 0.0, 1000.0, "I gain")),
      settable(real("kd_A_s_per_rad", "Derivative gain", plain("A s/rad"), 0.0, 10.0, "D gain")),
      settable(real("velocity_ff_A_s_per_rad", "Velocity feed-forward", plain("A s/rad"), 0.0, 10.0,
                    "current per motor speed")),
      settable(real("acceleration_ff_A_s2_per_rad", "Acceleration feed-forward", plain("A s^2/rad"), 0.0,
                    1.0, "current per motor acceleration")),
      settable(real("max_velocity_rad_per_s", "Move speed limit", plain("rad/s"), 1.0, 2000.0,
                    "motor shaft speed of a level change (rad/s)")),
      settable(real("max_acceleration_rad_per_s2", "Move acceleration limit", plain("rad/s^2"), 1.0, 1e6,
                    "motor shaft acceleration of a level change (rad/s^2)")),
      settable(real("current_limit_A", "Current limit", plain("A"), 0.01, 5.0, "motor current limit (A)")),
  }, kSemiActive));
  body.push_back(object("settings", "settings sheet of a passive device", {
      settable(text("spring_part", StringRule::Identifier, "spring part number", {}, kPassive)),
      settable(real("spring_stiffness_N_per_m", "Spring stiffness", units::newtonPerMm(), 100.0, 100000.0,
                    "spring (group) stiffness (N/m)", kPassive)),
      settable(real("pretension_m", "Pretension", mm, 0.0, 0.1, "spring pretension / extra cavity (m)", kPassive)),
      settable(integer("pulley_hole", "Pulley hole", 1, 9, "mounting hole of pulley 2", kPassivePulley)),
      settable(real("pulley_hole_angle_rad", "Pulley hole angle alpha", deg, 0.0, degToRad(90.0),
                    "alpha of that hole (rad)", kPassivePulley)),
      settable(integer("beta_slot", "Beta slot", 0, 20, "slot of pulleys 3 and 4 on the rail", kPassivePulley)),
      settable(real("beta_rad", "Rail angle beta", deg, degToRad(-30.0), degToRad(30.0),
                    "beta of that slot (rad)", kPassivePulley)),
      settable(real("hinge_start_angle_rad", "Hinge start angle alpha_0", deg, 0.0, kPi,
                    "hinge angle with the spring relaxed (rad)", kPassiveSpringCam)),
  }, kPassive));
  return object("body", "the signed content", std::move(body));
}

FieldNode makeFile() {
  FieldNode sig = object("signature", "Ed25519 signature of the compact canonical body", {
      text("algorithm", StringRule::Enum, "signature algorithm", {"ed25519"}),
      hex("key_id", 16, "first 16 hex digits of SHA-256 over the public key"),
      hex("value", 128, "the 64-byte signature in hex"),
  });
  sig.optional = true;
  return object("", "Exo Studio device configuration file", {
      makeBody(),
      text("format", StringRule::Enum, "file format name", {kFormatName}),
      hex("sha256", 64, "SHA-256 of the compact canonical body, hex"),
      sig,
  });
}

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

bool isHex(const std::string& s, std::size_t len) {
  return s.size() == len && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

bool isSemver(const std::string& s) {
  int parts = 0, digits = 0;
  for (char c : s) {
    if (c >= '0' && c <= '9') {
      if (++digits > 4) return false;
    } else if (c == '.' && digits > 0 && parts < 2) {
      ++parts;
      digits = 0;
    } else {
      return false;
    }
  }
  return parts == 2 && digits > 0;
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
      if (!v.is_object()) { out.push_back(path + ": expected an object, got " + describeValue(v)); return; }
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
        if (!listed) out.push_back(joinPath(path, describeValue(json(it.key()))) + ": unknown field");
      }
      return;
    }
    case FieldType::Array: {
      if (!v.is_array()) { out.push_back(path + ": expected an array, got " + describeValue(v)); return; }
      if (v.size() < node.min_items || v.size() > node.max_items) {
        out.push_back(path + ": expected " + std::to_string(node.min_items) +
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
        out.push_back(path + ": expected " + (node.type == FieldType::Integer ? "an integer" : "a number") +
                      " in " + (node.param.unit.si.empty() ? "(no unit)" : node.param.unit.si) +
                      ", got " + describeValue(v));
        return;
      }
      double x = v.get<double>();
      // Reals are stored with 9 significant digits (D-CONFIG-2): a bound like 170 deg in rad
      // reads back up to 5e-10 relative away, so allow 1e-8 relative at the bounds.
      const double tol = 1e-8 * std::max(std::fabs(node.param.min_value), std::fabs(node.param.max_value));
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
      if (!v.is_string()) { out.push_back(path + ": expected a string, got " + describeValue(v)); return; }
      const std::string& s = v.get_ref<const std::string&>();
      bool ok = false;
      std::string expected;
      switch (node.rule) {
        case StringRule::Enum:
          ok = std::find(node.enum_values.begin(), node.enum_values.end(), s) != node.enum_values.end();
          expected = "one of";
          for (const auto& e : node.enum_values) expected += " \"" + e + "\"";
          break;
        case StringRule::Semver: ok = isSemver(s); expected = "a version major.minor.patch"; break;
        case StringRule::Identifier:
          ok = isIdentifier(s);
          expected = "1-64 characters A-Z a-z 0-9 . _ - starting with a letter or digit";
          break;
        case StringRule::Hex:
          ok = isHex(s, node.hex_length);
          expected = std::to_string(node.hex_length) + " lower-case hex digits";
          break;
      }
      if (!ok) out.push_back(path + " = " + describeValue(v) + " is not accepted: expected " + expected);
      return;
    }
  }
}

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
        case StringRule::Enum: s["enum"] = node.enum_values; break;
        case StringRule::Semver: s["pattern"] = "^[0-9]{1,4}\\.[0-9]{1,4}\\.[0-9]{1,4}$"; break;
        case StringRule::Identifier: s["pattern"] = "^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$"; break;
        case StringRule::Hex: s["pattern"] = "^[0-9a-f]{" + std::to_string(node.hex_length) + "}$"; break;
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

void collectLeaves(const FieldNode& node, const std::string& path, unsigned kind,
                   std::vector<std::string>& out) {
  for (const auto& c : node.children) {
    if ((c.kinds & kind) == 0) continue;
    const std::string p = joinPath(path, c.key);
    if (c.type == FieldType::Object) collectLeaves(c, p, kind, out);
    else if (c.type == FieldType::Array) collectLeaves(c.children[0], p, kind, out);
    else out.push_back(p);
  }
}

}  // namespace

unsigned kindBit(DeviceKind kind) {
  switch (kind) {
    case DeviceKind::SemiActive: return kSemiActive;
    case DeviceKind::PassivePulley: return kPassivePulley;
    case DeviceKind::PassiveSpringCam: return kPassiveSpringCam;
  }
  return 0;
}

const FieldNode& fileLayout() {
  static const FieldNode file = makeFile();
  return file;
}

const FieldNode& bodyLayout() { return fileLayout().children[0]; }

const FieldNode* findBodyField(const std::string& path) {
  const FieldNode* node = &bodyLayout();
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (node->type == FieldType::Array) node = &node->children[0];
    const FieldNode* next = nullptr;
    for (const auto& c : node->children)
      if (c.key == key) next = &c;
    if (next == nullptr) return nullptr;
    node = next;
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
  return nullptr;
}

std::vector<std::string> checkBodyStructure(const nlohmann::json& body) {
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

std::vector<std::string> layoutLeafPaths(unsigned kind_mask) {
  std::vector<std::string> out;
  collectLeaves(bodyLayout(), "", kind_mask, out);
  std::sort(out.begin(), out.end());
  return out;
}

nlohmann::json generateJsonSchema() {
  json s = schemaOf(fileLayout());
  json out;
  out["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  out["$id"] = "https://exostudio.example/schema/device-config-v" + std::to_string(kFormatVersion) + ".json";
  out["title"] = "Exo Studio device configuration, format version " + std::to_string(kFormatVersion);
  out["x-generated-by"] = "exo::config::generateJsonSchema (core/config/src/schema.cpp); do not edit by hand";
  for (auto it = s.begin(); it != s.end(); ++it) out[it.key()] = it.value();
  // Which members each device kind carries: conditionals on body.device.kind.
  json conditions = json::array();
  for (DeviceKind k : {DeviceKind::SemiActive, DeviceKind::PassivePulley, DeviceKind::PassiveSpringCam}) {
    json kind_is;
    kind_is["properties"]["body"]["properties"]["device"]["properties"]["kind"]["const"] = toString(k);
    json then;
    then["properties"]["body"] = kindRules(bodyLayout(), k);
    conditions.push_back({{"if", kind_is}, {"then", then}});
  }
  out["allOf"] = conditions;
  return out;
}

}  // namespace exo::config
