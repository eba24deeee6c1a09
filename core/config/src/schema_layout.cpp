// The device file layout (D-CONFIG-4): the one table of every field the reader checks, the
// JSON Schema describes and --set may change (schema_check.cpp, json_schema.cpp read it).
// Ranges here are the structural sanity bounds of each field; the physical and safety limits
// that depend on the device and the wearer are checked in validate.cpp against the file's own
// `limits` section. The wearer's and the rail angle's ranges are their metadata's (wearer.hpp,
// pulley_geometry.hpp), not numbers written again here.

#include "exo/config/schema.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/pulley_geometry.hpp"
#include "schema_path.hpp"

namespace exo::config {
namespace {

using detail::joinPath;
using nlohmann::json;

DisplayUnit plain(const std::string& si) {
  return {si, si, 1.0};
}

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

// A real leaf whose label, unit and range are `m`'s (the quantity's own metadata), under the
// file's key (which carries the SI unit: "beta_rad").
FieldNode realOf(const ParamMeta& m, const std::string& key, const std::string& description,
                 unsigned kinds = kAllKinds) {
  return real(key, m.label, m.unit, m.min_value, m.max_value, description, kinds);
}

// The rail angle's metadata of a rope generator.
ParamMeta ropeBeta(torque::RopeExit exit) {
  for (const ParamMeta& m : torque::ropeGeometryParams(exit))
    if (m.key == "beta") return m;
  throw std::logic_error("ropeGeometryParams has no beta");
}

// The keys of an enumeration table (sexChoices(), segmentTableChoices()).
template <class E>
std::vector<std::string> keysOf(const std::vector<EnumChoice<E>>& choices) {
  std::vector<std::string> keys;
  for (const auto& c : choices) keys.push_back(c.key);
  return keys;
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

// Only when the device has parts on the arm: the target carries them too (D-PART-8).
FieldNode targetPartsField() {
  using namespace load_case_param;
  const auto& lp = loadCaseParams();
  FieldNode parts;
  parts.key = "target_device_parts";
  parts.type = FieldType::Array;
  parts.kinds = kSemiActive;
  parts.optional = true;
  parts.description = "the device's parts on the arm, which level 1's target carries too";
  parts.min_items = 1;
  parts.max_items = kMaxDeviceParts;
  parts.children.push_back(
      object("", "one part, as a point mass at its centre of mass",
             {
                 text("segment", StringRule::Enum, "the segment it rides on",
                      {toString(ArmSegment::kUpperArm), toString(ArmSegment::kForearm)}),
                 realOf(lp[kDeviceMass], "mass_kg", "mass of the part (kg)"),
                 realOf(lp[kDeviceDistance], "com_m",
                        "centre of mass along the segment from its proximal joint (m)"),
             }));
  return parts;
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
  f.push_back(
      real("nut_travel_m", "Nut travel", mm, -0.5, 0.5, "nut position from the encoder zero (m)"));
  f.push_back(real("spring_extension_m", "Spring extension", mm, -0.5, 0.5,
                   "spring group extension (m); <= 0 means the wire is slack"));
  f.push_back(real("spindle_angle_rad", "Spindle angle", plain("rad"), -2.0 * kPi * 1000.0,
                   2.0 * kPi * 1000.0, "spindle angle from the zero (rad), 2 pi x_n / p"));
  f.push_back(integer("motor_target_counts", "Motor target", -2147483647.0, 2147483647.0,
                      "motor position command (encoder counts)", kAllKinds, "count"));
  return f;
}

// The body's sections, in the order makeBody lists them.
FieldNode deviceSection() {
  const std::string semver = "major.minor.patch";
  return object("device", "which device the file is for",
                {
                    text("kind", StringRule::Enum, "device kind",
                         {"semi_active", "passive_pulley", "passive_spring_cam"}),
                    settable(text("model", StringRule::Identifier, "device model, e.g. HIT-SASE")),
                    settable(text("serial", StringRule::Identifier, "serial number of the device")),
                    settable(text("firmware_min_version", StringRule::Semver,
                                  "oldest firmware that may load it (" + semver + ")")),
                    settable(text("firmware_max_version", StringRule::Semver,
                                  "newest firmware that may load it (" + semver + ")")),
                });
}

FieldNode wearerSection() {
  const DisplayUnit nm = units::newtonMetre();
  return object(
      "wearer", "the wearer the assistance is made for",
      {
          realOf(wearerParams()[wearer_param::kHeight], "height_m", "stature H (m)"),
          realOf(wearerParams()[wearer_param::kMass], "mass_kg", "body mass M (kg)"),
          text("sex", StringRule::Enum, "sex of the segment table", keysOf(sexChoices())),
          text("segment_table", StringRule::Enum, "anthropometric table",
               keysOf(segmentTableChoices())),
          real("load_torque_90deg_Nm", "Arm load at 90 deg", nm, 0.0, 200.0,
               "tau_load(90 deg), straight arm, no tool (N m)"),
          // Only when level 1 follows the tool-inclusive target (D-FIT-10).
          optional(realOf(loadCaseParams()[load_case_param::kToolMass], "target_tool_mass_kg",
                          "the target includes a tool of this mass at the hand (kg)", kSemiActive)),
          targetPartsField(),
      });
}

FieldNode limitsSection() {
  const DisplayUnit mm = units::millimetre(), deg = units::degree(), nm = units::newtonMetre();
  return object(
      "limits", "hard limits the device enforces",
      {
          settable(real("max_assist_torque_Nm", "Maximum assist torque", nm, 0.0, 50.0,
                        "no assist torque may exceed this (N m)")),
          settable(real("max_load_fraction", "Maximum fraction of the arm load", units::percent(),
                        0.0, 1.0, "assist torque / tau_load(90 deg) at most this")),
          settable(real("max_flexion_rad", "Flexion limit", deg, degToRad(90.0), degToRad(170.0),
                        "shoulder flexion limit (rad), at most the 170 deg safety limit")),
          settable(real("nut_travel_min_m", "Nut travel minimum", mm, -0.5, 0.0,
                        "lowest nut position the screw allows (m)", kSemiActive)),
          settable(real("nut_travel_max_m", "Nut travel maximum", mm, 0.0, 0.5,
                        "highest nut position the screw allows (m)", kSemiActive)),
          settable(real("max_spring_extension_m", "Spring extension maximum", mm, 0.0, 0.5,
                        "longest safe extension of the spring group (m)", kSemiActive)),
      });
}

FieldNode pataSection() {
  const DisplayUnit deg = units::degree();
  return object("pata", "peak assistive torque angle and rail angle",
                {
                    optional(real("task_angle_rad", "Task angle", deg, 0.0, kPi,
                                  "task angle the PATA was chosen for (rad)")),
                    real("pata_rad", "PATA", deg, 0.0, kPi, "peak assistive torque angle (rad)"),
                    realOf(ropeBeta(torque::RopeExit::FixedPulley), "beta_rad", "rail angle (rad)"),
                },
                kSemiActive);
}

FieldNode mechanismSection() {
  const DisplayUnit mm = units::millimetre();
  return object(
      "mechanism", "constants the device uses to move between levels (from the torque model)",
      {
          real("spring_stiffness_N_per_m", "Spring stiffness K", units::newtonPerMm(), 1000.0,
               100000.0, "stiffness of the parallel spring group (N/m)"),
          real("wire_preload_m", "Wire preload l_0", mm, 0.0, 0.05,
               "extension keeping the wire taut (m)"),
          real("level_step_m", "Level step", mm, 0.001, 0.02, "nut travel between levels (m)"),
          real("screw_pitch_m", "Screw pitch", mm, 1e-4, 0.01,
               "ball-screw lead (m per spindle turn)"),
          real("gear_ratio", "Gear ratio", units::dimensionless(), 1.0, 2000.0,
               "motor turns per spindle turn"),
          integer("encoder_counts_per_turn", "Encoder resolution", 1, 65536,
                  "encoder counts per motor turn (quadrature)", kAllKinds, "count"),
      },
      kSemiActive);
}

FieldNode levelsSection() {
  FieldNode levels;
  levels.key = "levels";
  levels.type = FieldType::Array;
  levels.kinds = kSemiActive;
  levels.description = "assistance levels 1..3 in order";
  levels.min_items = levels.max_items = 3;
  levels.children.push_back(object("", "one assistance level", levelFields(false)));
  return levels;
}

FieldNode controllerSection() {
  return object(
      "controller", "motor position loop (error in rad of the motor shaft, output in A)",
      {
          settable(real("control_rate_Hz", "Control rate", plain("Hz"), 100.0, 20000.0,
                        "loop rate (Hz)")),
          settable(real("kp_A_per_rad", "Proportional gain", plain("A/rad"), 0.0, 100.0, "P gain")),
          settable(
              real("ki_A_per_rad_s", "Integral gain", plain("A/(rad s)"), 0.0, 1000.0, "I gain")),
          settable(
              real("kd_A_s_per_rad", "Derivative gain", plain("A s/rad"), 0.0, 10.0, "D gain")),
          settable(real("velocity_ff_A_s_per_rad", "Velocity feed-forward", plain("A s/rad"), 0.0,
                        10.0, "current per motor speed")),
          settable(real("acceleration_ff_A_s2_per_rad", "Acceleration feed-forward",
                        plain("A s^2/rad"), 0.0, 1.0, "current per motor acceleration")),
          settable(real("max_velocity_rad_per_s", "Move speed limit", plain("rad/s"), 1.0, 2000.0,
                        "motor shaft speed of a level change (rad/s)")),
          settable(real("max_acceleration_rad_per_s2", "Move acceleration limit", plain("rad/s^2"),
                        1.0, 1e6, "motor shaft acceleration of a level change (rad/s^2)")),
          settable(real("current_limit_A", "Current limit", plain("A"), 0.01, 5.0,
                        "motor current limit (A)")),
      },
      kSemiActive);
}

FieldNode settingsSection() {
  const DisplayUnit mm = units::millimetre(), deg = units::degree();
  return object(
      "settings", "settings sheet of a passive device",
      {
          settable(text("spring_part", StringRule::Identifier, "spring part number", {}, kPassive)),
          settable(real("spring_stiffness_N_per_m", "Spring stiffness", units::newtonPerMm(), 100.0,
                        100000.0, "spring (group) stiffness (N/m)", kPassive)),
          settable(real("pretension_m", "Pretension", mm, 0.0, 0.1,
                        "spring pretension / extra cavity (m)", kPassive)),
          settable(integer("pulley_hole", "Pulley hole", 1, 9, "mounting hole of pulley 2",
                           kPassivePulley)),
          settable(real("pulley_hole_angle_rad", "Pulley hole angle alpha", deg, 0.0,
                        degToRad(90.0), "alpha of that hole (rad)", kPassivePulley)),
          settable(integer("beta_slot", "Beta slot", 0, 20, "slot of pulleys 3 and 4 on the rail",
                           kPassivePulley)),
          settable(realOf(ropeBeta(torque::RopeExit::GuidePulley), "beta_rad",
                          "beta of that slot (rad)", kPassivePulley)),
          settable(real("hinge_start_angle_rad", "Hinge start angle alpha_0", deg, 0.0, kPi,
                        "hinge angle with the spring relaxed (rad)", kPassiveSpringCam)),
      },
      kPassive);
}

FieldNode makeBody() {
  std::vector<FieldNode> body;
  body.push_back(integer("format_version", "Format version", kFormatVersion, kFormatVersion,
                         "version of this layout; older files are migrated on reading"));
  body.push_back(
      text("studio_version", StringRule::Semver, "Exo Studio version that wrote the file"));
  body.push_back(deviceSection());
  body.push_back(wearerSection());
  body.push_back(limitsSection());
  body.push_back(pataSection());
  body.push_back(mechanismSection());
  body.push_back(text("levels_model", StringRule::Identifier,
                      "torque model that computed the levels", {}, kSemiActive));
  body.push_back(levelsSection());
  body.push_back(
      object("free_mode", "free mode: wire slack, no assist", levelFields(true), kSemiActive));
  body.push_back(controllerSection());
  body.push_back(settingsSection());
  return object("body", "the signed content", std::move(body));
}

FieldNode makeFile() {
  FieldNode sig =
      object("signature", "Ed25519 signature of the compact canonical body",
             {
                 text("algorithm", StringRule::Enum, "signature algorithm", {"ed25519"}),
                 hex("key_id", 16, "first 16 hex digits of SHA-256 over the public key"),
                 hex("value", 128, "the 64-byte signature in hex"),
             });
  sig.optional = true;
  return object("", "Exo Studio device configuration file",
                {
                    makeBody(),
                    text("format", StringRule::Enum, "file format name", {kFormatName}),
                    hex("sha256", 64, "SHA-256 of the compact canonical body, hex"),
                    sig,
                });
}

void collectLeaves(const FieldNode& node, const std::string& path, unsigned kind,
                   std::vector<std::string>& out) {
  for (const auto& c : node.children) {
    if ((c.kinds & kind) == 0) continue;
    const std::string p = joinPath(path, c.key);
    if (c.type == FieldType::Object)
      collectLeaves(c, p, kind, out);
    else if (c.type == FieldType::Array)
      collectLeaves(c.children[0], p, kind, out);
    else
      out.push_back(p);
  }
}

}  // namespace

unsigned kindBit(DeviceKind kind) {
  switch (kind) {
    case DeviceKind::SemiActive:
      return kSemiActive;
    case DeviceKind::PassivePulley:
      return kPassivePulley;
    case DeviceKind::PassiveSpringCam:
      return kPassiveSpringCam;
  }
  return 0;
}

const FieldNode& fileLayout() {
  static const FieldNode file = makeFile();
  return file;
}

const FieldNode& bodyLayout() {
  return fileLayout().children[0];
}

const FieldNode* findBodyField(const std::string& path) {
  const FieldNode* node = &bodyLayout();
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string key =
        path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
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

std::vector<std::string> layoutLeafPaths(unsigned kind_mask) {
  std::vector<std::string> out;
  collectLeaves(bodyLayout(), "", kind_mask, out);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace exo::config
