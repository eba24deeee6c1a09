#include "exo/config/codec.hpp"

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/parse_number.hpp"
#include "exo/config/canonical_json.hpp"
#include "exo/config/schema.hpp"

namespace exo::config {
namespace {

using nlohmann::json;

json levelJson(const Level& l, bool free_mode) {
  json j;
  if (!free_mode) {
    j["level"] = l.level;
    j["name"] = l.name;
    j["peak_torque_Nm"] = l.peak_torque_Nm;
  }
  j["nut_travel_m"] = l.nut_travel_m;
  j["spring_extension_m"] = l.spring_extension_m;
  j["spindle_angle_rad"] = l.spindle_angle_rad;
  j["motor_target_counts"] = l.motor_target_counts;
  return j;
}

Level levelOf(const json& j, bool free_mode) {
  Level l;
  if (free_mode) {
    l.level = 0;
    l.name = "free";
    l.peak_torque_Nm = 0.0;
  } else {
    l.level = j.at("level").get<int>();
    l.name = j.at("name").get<std::string>();
    l.peak_torque_Nm = j.at("peak_torque_Nm").get<double>();
  }
  l.nut_travel_m = j.at("nut_travel_m").get<double>();
  l.spring_extension_m = j.at("spring_extension_m").get<double>();
  l.spindle_angle_rad = j.at("spindle_angle_rad").get<double>();
  l.motor_target_counts = j.at("motor_target_counts").get<std::int64_t>();
  return l;
}

}  // namespace

std::string toString(DeviceKind kind) {
  switch (kind) {
    case DeviceKind::SemiActive:
      return "semi_active";
    case DeviceKind::PassivePulley:
      return "passive_pulley";
    case DeviceKind::PassiveSpringCam:
      return "passive_spring_cam";
  }
  return "?";
}

DeviceKind parseDeviceKind(const std::string& name) {
  if (name == "semi_active") return DeviceKind::SemiActive;
  if (name == "passive_pulley") return DeviceKind::PassivePulley;
  if (name == "passive_spring_cam") return DeviceKind::PassiveSpringCam;
  throw InputError(
      "device.kind",
      "device kind '" + name +
          "' is not known: expected semi_active, passive_pulley or passive_spring_cam");
}

json toBody(const DeviceConfig& c) {
  json b;
  b["format_version"] = c.format_version;
  b["studio_version"] = c.studio_version;
  b["device"] = {{"kind", toString(c.device.kind)},
                 {"model", c.device.model},
                 {"serial", c.device.serial},
                 {"firmware_min_version", c.device.firmware_min_version},
                 {"firmware_max_version", c.device.firmware_max_version}};
  const WearerSpec& w = c.wearer.spec;
  b["wearer"] = {{"height_m", w.height_m},
                 {"mass_kg", w.mass_kg},
                 {"sex", exo::toString(w.sex)},
                 {"segment_table", exo::toString(w.table)},
                 {"load_torque_90deg_Nm", c.wearer.load_torque_90deg_Nm}};
  if (c.wearer.target_tool_mass_kg)  // only for the tool-inclusive target (D-FIT-10)
    b["wearer"]["target_tool_mass_kg"] = *c.wearer.target_tool_mass_kg;
  if (!c.wearer.target_device_parts.empty()) {  // only when the device has parts (D-PART-8)
    json parts = json::array();
    for (const PartRecord& r : c.wearer.target_device_parts)
      parts.push_back(
          {{"segment", exo::toString(r.segment)}, {"mass_kg", r.mass_kg}, {"com_m", r.com_m}});
    b["wearer"]["target_device_parts"] = parts;
  }
  const HardLimits& L = c.limits;
  b["limits"] = {{"max_assist_torque_Nm", L.max_assist_torque_Nm},
                 {"max_load_fraction", L.max_load_fraction},
                 {"max_flexion_rad", L.max_flexion_rad}};
  if (c.device.kind == DeviceKind::SemiActive) {
    b["limits"]["nut_travel_min_m"] = L.nut_travel_min_m;
    b["limits"]["nut_travel_max_m"] = L.nut_travel_max_m;
    b["limits"]["max_spring_extension_m"] = L.max_spring_extension_m;
  }
  if (c.pata) {
    b["pata"] = {{"pata_rad", c.pata->pata_rad}, {"beta_rad", c.pata->beta_rad}};
    if (c.pata->task_angle_rad) b["pata"]["task_angle_rad"] = *c.pata->task_angle_rad;
  }
  if (c.mechanism) {
    const MechanismRecord& m = *c.mechanism;
    b["mechanism"] = {{"spring_stiffness_N_per_m", m.spring_stiffness_N_per_m},
                      {"wire_preload_m", m.wire_preload_m},
                      {"level_step_m", m.level_step_m},
                      {"screw_pitch_m", m.drive.screw_pitch_m},
                      {"gear_ratio", m.drive.gear_ratio},
                      {"encoder_counts_per_turn", m.drive.counts_per_turn}};
  }
  if (c.device.kind == DeviceKind::SemiActive) {
    b["levels_model"] = c.levels_model;
    b["levels"] = json::array();
    for (const Level& l : c.levels) b["levels"].push_back(levelJson(l, false));
  }
  if (c.free_mode) b["free_mode"] = levelJson(*c.free_mode, true);
  if (c.controller) {
    const ControllerGains& g = *c.controller;
    b["controller"] = {{"control_rate_Hz", g.control_rate_Hz},
                       {"kp_A_per_rad", g.kp_A_per_rad},
                       {"ki_A_per_rad_s", g.ki_A_per_rad_s},
                       {"kd_A_s_per_rad", g.kd_A_s_per_rad},
                       {"velocity_ff_A_s_per_rad", g.velocity_ff_A_s_per_rad},
                       {"acceleration_ff_A_s2_per_rad", g.acceleration_ff_A_s2_per_rad},
                       {"max_velocity_rad_per_s", g.max_velocity_rad_per_s},
                       {"max_acceleration_rad_per_s2", g.max_acceleration_rad_per_s2},
                       {"current_limit_A", g.current_limit_A}};
  }
  if (c.settings) {
    const PassiveSettings& s = *c.settings;
    json j = {{"spring_part", s.spring_part},
              {"spring_stiffness_N_per_m", s.spring_stiffness_N_per_m},
              {"pretension_m", s.pretension_m}};
    if (s.pulley_hole) j["pulley_hole"] = *s.pulley_hole;
    if (s.pulley_hole_angle_rad) j["pulley_hole_angle_rad"] = *s.pulley_hole_angle_rad;
    if (s.beta_slot) j["beta_slot"] = *s.beta_slot;
    if (s.beta_rad) j["beta_rad"] = *s.beta_rad;
    if (s.hinge_start_angle_rad) j["hinge_start_angle_rad"] = *s.hinge_start_angle_rad;
    b["settings"] = j;
  }
  return b;
}

DeviceConfig fromBody(const json& b) {
  const auto problems = validateBodyStructure(b);
  if (!problems.empty()) {
    std::string msg = "the configuration body is not valid:";
    for (const auto& p : problems) msg += "\n  - " + p;
    throw InputError("body", msg);
  }
  DeviceConfig c;
  c.format_version = b.at("format_version").get<int>();
  c.studio_version = b.at("studio_version").get<std::string>();
  const json& d = b.at("device");
  c.device.kind = parseDeviceKind(d.at("kind").get<std::string>());
  c.device.model = d.at("model").get<std::string>();
  c.device.serial = d.at("serial").get<std::string>();
  c.device.firmware_min_version = d.at("firmware_min_version").get<std::string>();
  c.device.firmware_max_version = d.at("firmware_max_version").get<std::string>();
  const json& w = b.at("wearer");
  c.wearer.spec.height_m = w.at("height_m").get<double>();
  c.wearer.spec.mass_kg = w.at("mass_kg").get<double>();
  c.wearer.spec.sex = parseSex(w.at("sex").get<std::string>());
  c.wearer.spec.table = parseSegmentTableId(w.at("segment_table").get<std::string>());
  c.wearer.load_torque_90deg_Nm = w.at("load_torque_90deg_Nm").get<double>();
  if (w.contains("target_tool_mass_kg"))
    c.wearer.target_tool_mass_kg = w.at("target_tool_mass_kg").get<double>();
  if (w.contains("target_device_parts"))
    for (const json& r : w.at("target_device_parts"))
      c.wearer.target_device_parts.push_back({parseArmSegment(r.at("segment").get<std::string>()),
                                              r.at("mass_kg").get<double>(),
                                              r.at("com_m").get<double>()});
  const json& L = b.at("limits");
  c.limits.max_assist_torque_Nm = L.at("max_assist_torque_Nm").get<double>();
  c.limits.max_load_fraction = L.at("max_load_fraction").get<double>();
  c.limits.max_flexion_rad = L.at("max_flexion_rad").get<double>();
  if (c.device.kind == DeviceKind::SemiActive) {
    c.limits.nut_travel_min_m = L.at("nut_travel_min_m").get<double>();
    c.limits.nut_travel_max_m = L.at("nut_travel_max_m").get<double>();
    c.limits.max_spring_extension_m = L.at("max_spring_extension_m").get<double>();
    const json& p = b.at("pata");
    PataRecord pr;
    pr.pata_rad = p.at("pata_rad").get<double>();
    pr.beta_rad = p.at("beta_rad").get<double>();
    if (p.contains("task_angle_rad")) pr.task_angle_rad = p.at("task_angle_rad").get<double>();
    c.pata = pr;
    const json& m = b.at("mechanism");
    MechanismRecord mr;
    mr.spring_stiffness_N_per_m = m.at("spring_stiffness_N_per_m").get<double>();
    mr.wire_preload_m = m.at("wire_preload_m").get<double>();
    mr.level_step_m = m.at("level_step_m").get<double>();
    mr.drive.screw_pitch_m = m.at("screw_pitch_m").get<double>();
    mr.drive.gear_ratio = m.at("gear_ratio").get<double>();
    mr.drive.counts_per_turn = m.at("encoder_counts_per_turn").get<std::int64_t>();
    c.mechanism = mr;
    c.levels_model = b.at("levels_model").get<std::string>();
    for (const json& l : b.at("levels")) c.levels.push_back(levelOf(l, false));
    c.free_mode = levelOf(b.at("free_mode"), true);
    const json& g = b.at("controller");
    ControllerGains cg;
    cg.control_rate_Hz = g.at("control_rate_Hz").get<double>();
    cg.kp_A_per_rad = g.at("kp_A_per_rad").get<double>();
    cg.ki_A_per_rad_s = g.at("ki_A_per_rad_s").get<double>();
    cg.kd_A_s_per_rad = g.at("kd_A_s_per_rad").get<double>();
    cg.velocity_ff_A_s_per_rad = g.at("velocity_ff_A_s_per_rad").get<double>();
    cg.acceleration_ff_A_s2_per_rad = g.at("acceleration_ff_A_s2_per_rad").get<double>();
    cg.max_velocity_rad_per_s = g.at("max_velocity_rad_per_s").get<double>();
    cg.max_acceleration_rad_per_s2 = g.at("max_acceleration_rad_per_s2").get<double>();
    cg.current_limit_A = g.at("current_limit_A").get<double>();
    c.controller = cg;
  } else {
    const json& s = b.at("settings");
    PassiveSettings ps;
    ps.spring_part = s.at("spring_part").get<std::string>();
    ps.spring_stiffness_N_per_m = s.at("spring_stiffness_N_per_m").get<double>();
    ps.pretension_m = s.at("pretension_m").get<double>();
    if (s.contains("pulley_hole")) ps.pulley_hole = s.at("pulley_hole").get<std::int64_t>();
    if (s.contains("pulley_hole_angle_rad"))
      ps.pulley_hole_angle_rad = s.at("pulley_hole_angle_rad").get<double>();
    if (s.contains("beta_slot")) ps.beta_slot = s.at("beta_slot").get<std::int64_t>();
    if (s.contains("beta_rad")) ps.beta_rad = s.at("beta_rad").get<double>();
    if (s.contains("hinge_start_angle_rad"))
      ps.hinge_start_angle_rad = s.at("hinge_start_angle_rad").get<double>();
    c.settings = ps;
  }
  return c;
}

DeviceConfig canonicalized(const DeviceConfig& config) {
  return fromBody(json::parse(canonicalCompact(toBody(config))));
}

int bodyVersion(const json& body) {
  if (!body.is_object() || !body.contains("format_version")) return 0;
  const json& v = body["format_version"];
  if (!v.is_number_integer()) return 0;
  const auto x = v.get<std::int64_t>();
  return (x >= 0 && x <= 1000000) ? static_cast<int>(x) : 0;
}

std::string describeFormatVersion(const json& body) {
  if (!body.is_object() || !body.contains("format_version")) return "missing";
  const json& v = body["format_version"];
  if (!v.is_number_integer()) return "not an integer (" + quoteExcerpt(v.dump()) + ")";
  return v.dump();  // the integer as written, even beyond 32 bits (issue 9)
}

std::vector<std::string> findVersionMismatches(const json& body) {
  std::vector<std::string> out;
  const int version = bodyVersion(body);
  if (version < kOldestFormatVersion || version > kFormatVersion) return out;
  const std::string said = "format_version is " + std::to_string(version) + " but ";
  auto entry = [&](const json& e, const std::string& where) {
    if (!e.is_object()) return;
    if (version == 1 && e.contains("motor_target_counts"))
      out.push_back(said + where +
                    ".motor_target_counts is a version 2 field (version 1 stores "
                    "motor_target_turns)");
    if (version >= 2 && e.contains("motor_target_turns"))
      out.push_back(said + where +
                    ".motor_target_turns is a version 1 field (version 2 stores "
                    "motor_target_counts)");
  };
  if (body.contains("levels") && body["levels"].is_array())
    for (std::size_t i = 0; i < body["levels"].size() && i < 16; ++i)
      entry(body["levels"][i], "levels[" + std::to_string(i) + "]");
  if (body.contains("free_mode")) entry(body["free_mode"], "free_mode");
  if (version == 1 && body.contains("mechanism") && body["mechanism"].is_object() &&
      body["mechanism"].contains("encoder_counts_per_turn"))
    out.push_back(said +
                  "mechanism.encoder_counts_per_turn is a version 2 field (version 1 implies " +
                  std::to_string(kVersion1CountsPerTurn) + " counts per motor turn)");
  return out;
}

Migration migrateBody(json body) {
  Migration m;
  m.from_version = bodyVersion(body);
  if (m.from_version < kOldestFormatVersion || m.from_version > kFormatVersion) {
    throw InputError(
        "format_version",
        "format version " +
            (m.from_version == 0 ? std::string("(missing)") : std::to_string(m.from_version)) +
            " is not supported: this reader reads versions " +
            std::to_string(kOldestFormatVersion) + " to " + std::to_string(kFormatVersion));
  }
  // D-BAD-DEV-2: a body of another version than it says is refused, not half migrated.
  if (const auto wrong = findVersionMismatches(body); !wrong.empty())
    throw InputError("format_version", wrong.front());
  if (m.from_version == 1) {
    // docs/decisions.md D-CONFIG-1, D-CONFIG-12: motor turns -> encoder counts (x 4096).
    const auto counts_per_turn = static_cast<double>(kVersion1CountsPerTurn);
    auto convert = [&](json& entry, const std::string& where) {
      if (!entry.is_object() || !entry.contains("motor_target_turns")) return;
      json& t = entry["motor_target_turns"];
      if (!t.is_number()) return;  // left for the structural check (motor_target_counts missing)
      const double turns = t.get<double>();
      if (!std::isfinite(turns) || std::fabs(turns) > 2e6) return;
      entry["motor_target_counts"] = std::llround(turns * counts_per_turn);
      entry.erase("motor_target_turns");
      m.steps.push_back(where + ".motor_target_turns -> motor_target_counts (x " +
                        std::to_string(kVersion1CountsPerTurn) + ")");
    };
    if (body.contains("levels") && body["levels"].is_array())
      for (std::size_t i = 0; i < body["levels"].size(); ++i)
        convert(body["levels"][i], "levels[" + std::to_string(i) + "]");
    if (body.contains("free_mode")) convert(body["free_mode"], "free_mode");
    if (body.contains("mechanism") && body["mechanism"].is_object() &&
        !body["mechanism"].contains("encoder_counts_per_turn")) {
      body["mechanism"]["encoder_counts_per_turn"] = kVersion1CountsPerTurn;
      m.steps.push_back("mechanism.encoder_counts_per_turn = " +
                        std::to_string(kVersion1CountsPerTurn) + " (implied by version 1)");
    }
    body["format_version"] = 2;
    m.steps.push_back("format_version 1 -> 2");
  }
  m.body = std::move(body);
  return m;
}

}  // namespace exo::config
