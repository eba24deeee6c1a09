#include "project_parts.hpp"

#include "exo/common/check.hpp"
#include "exo/common/json_text.hpp"

namespace exo::project {

using nlohmann::json;

json partToJson(const DevicePart& p) {
  json j = {{"name", p.name},
            {"segment", toString(p.segment)},
            {"mass_kg", p.mass_kg},
            {"distance_m", p.distance_m},
            {"mesh", nullptr}};
  if (p.mesh) {
    const PartMesh& m = *p.mesh;
    j["mesh"] = {{"file", m.file},
                 {"unit", m.unit},
                 {"material", m.material},
                 {"volume_m3", m.volume_m3},
                 {"com_m", m.com_m},
                 {"inertia_m5", m.inertia_m5},
                 {"rotation_rad", m.rotation_rad}};
  }
  return j;
}

namespace {
bool isText(const json& o, const char* key) {
  const auto it = o.find(key);
  return it != o.end() && it->is_string();
}
bool isNumber(const json& o, const char* key) {
  const auto it = o.find(key);
  return it != o.end() && it->is_number();
}
template <std::size_t N>
bool numbers(const json& o, const char* key, std::array<double, N>& out) {
  const auto it = o.find(key);
  if (it == o.end() || !it->is_array() || it->size() != N) return false;
  for (std::size_t i = 0; i < N; ++i) {
    if (!(*it)[i].is_number()) return false;
    out[i] = (*it)[i].get<double>();
  }
  return true;
}

std::optional<PartMesh> meshFromJson(const json& m, std::string& why) {
  if (!m.is_object()) {
    why = "has a mesh that is not an object (" + describeJsonValue(m) + ")";
    return std::nullopt;
  }
  PartMesh out;
  if (!isText(m, "file") || !isText(m, "unit") || !isText(m, "material")) {
    why = "has a mesh without its file, unit and material (strings)";
    return std::nullopt;
  }
  out.file = m["file"].get<std::string>();
  out.unit = m["unit"].get<std::string>();
  out.material = m["material"].get<std::string>();
  if (out.unit != "mm" && out.unit != "m" && out.unit != "in") {
    why = "has a mesh read in unit '" + out.unit.substr(0, 20) + "' (expected mm, m or in)";
    return std::nullopt;
  }
  if (!isNumber(m, "volume_m3") || !numbers(m, "com_m", out.com_m) ||
      !numbers(m, "inertia_m5", out.inertia_m5) || !numbers(m, "rotation_rad", out.rotation_rad)) {
    why =
        "has a mesh without volume_m3 (a number), com_m (3 numbers), inertia_m5 (6) and "
        "rotation_rad (3)";
    return std::nullopt;
  }
  out.volume_m3 = m["volume_m3"].get<double>();
  return out;
}
}  // namespace

std::optional<DevicePart> partFromJson(const json& d, bool legacy, std::string& why) {
  if (!d.is_object()) {
    why = "must be an object, not " + describeJsonValue(d);
    return std::nullopt;
  }
  if (!isText(d, "name"))
    why = "has no name (a string)";
  else if (!isNumber(d, "mass_kg"))
    why = "has no mass_kg (a number)";
  else if (!isNumber(d, "distance_m"))
    why = "has no distance_m (a number)";
  else if (!legacy && !isText(d, "segment"))
    why = "has no segment (\"upper_arm\" or \"forearm\")";
  if (!why.empty()) return std::nullopt;
  DevicePart p(d["name"].get<std::string>(), d["mass_kg"].get<double>(),
               d["distance_m"].get<double>());
  if (legacy) return p;
  try {
    p.segment = parseArmSegment(d["segment"].get<std::string>());
  } catch (const InputError& e) {
    why = std::string("is not accepted: ") + e.what();
    return std::nullopt;
  }
  const auto mesh = d.find("mesh");
  if (mesh != d.end() && !mesh->is_null()) {
    p.mesh = meshFromJson(*mesh, why);
    if (!p.mesh) return std::nullopt;
  }
  return p;
}

}  // namespace exo::project
