#include "exo/config/project_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/control/controller_settings.hpp"

namespace exo::config {

using nlohmann::json;

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw InputError(key, "project " + source + ": " + (key.empty() ? "" : "'" + key + "' ") + what);
}

const json& member(const json& obj, const std::string& key, const std::string& path,
                   const std::string& source) {
  if (!obj.is_object()) fail(source, path, "must be an object");
  auto it = obj.find(key);
  if (it == obj.end()) fail(source, path.empty() ? key : path + "." + key, "is missing");
  return *it;
}

double number(const json& obj, const std::string& key, const std::string& path,
              const std::string& source) {
  const json& v = member(obj, key, path, source);
  if (!v.is_number()) fail(source, path + "." + key, "must be a number, not " + v.dump());
  return v.get<double>();
}

std::string text(const json& obj, const std::string& key, const std::string& path,
                 const std::string& source) {
  const json& v = member(obj, key, path, source);
  if (!v.is_string()) fail(source, path + "." + key, "must be a string, not " + v.dump());
  return v.get<std::string>();
}

// Re-throws a core check failure with the file named in front, keeping the field.
template <class F>
void checked(const std::string& source, F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    throw InputError(e.field(), "project " + source + ": " + e.what());
  }
}

}  // namespace

namespace {
// The file's keys of the wearer and the task are their metadata's keys (wearerParams(),
// loadCaseParams()), so the two cannot drift apart.
const std::string& wearerKey(std::size_t i) {
  return wearerParams()[i].key;
}
const std::string& taskKey(std::size_t i) {
  return loadCaseParams()[i].key;
}
}  // namespace

std::string formatProject(const Project& p) {
  using namespace load_case_param;
  json devices = json::array();
  for (const auto& d : p.task.device_masses)
    devices.push_back({{"name", d.name}, {"mass_kg", d.mass_kg}, {"distance_m", d.distance_m}});
  json j = {
      {"format", "exostudio-project"},
      {"version", kProjectFormatVersion},
      {"wearer",
       {{wearerKey(0), p.wearer.height_m},
        {wearerKey(1), p.wearer.mass_kg},
        {"sex", toString(p.wearer.sex)},
        {"table", toString(p.wearer.table)}}},
      {"task",
       {{taskKey(kElbow), p.task.elbow_flexion_rad},
        {taskKey(kToolMass), p.task.tool_mass_kg},
        {taskKey(kToolDistance),
         p.task.tool_distance_m ? json(*p.task.tool_distance_m) : json(nullptr)},
        {"device_masses", devices},
        {taskKey(kTaskAngle), p.task.task_angle_rad}}},
  };
  if (p.mechanism) {
    json params = json::object();
    for (const auto& [k, v] : p.mechanism->params) params[k] = v;
    j["mechanism"] = {{"id", p.mechanism->id}, {"preset", p.mechanism->preset}, {"params", params}};
  }
  json rom = json::object();
  const std::vector<double> rom_values = rom::toValues(p.rom_design);
  for (std::size_t i = 0; i < rom_values.size(); ++i)
    rom[rom::romDesignParams()[i].key] = rom_values[i];
  j["rom_design"] = rom;
  if (!p.controller.empty()) {
    json controller = json::object();
    for (const auto& [k, v] : p.controller) controller[k] = v;
    j["controller"] = controller;
  }
  return j.dump(2) + "\n";
}

Project parseProject(const std::string& body, const std::string& source) {
  json j;
  try {
    j = json::parse(body);
  } catch (const json::parse_error& e) {
    fail(source, "", std::string("is not valid JSON: ") + e.what());
  }
  if (!j.is_object()) fail(source, "", "must be a JSON object");
  if (text(j, "format", "", source) != "exostudio-project")
    fail(source, "format", "must be \"exostudio-project\"");
  const json& version = member(j, "version", "", source);
  if (!version.is_number_integer()) fail(source, "version", "must be an integer");
  if (version.get<int>() < 1 || version.get<int>() > kProjectFormatVersion)
    fail(source, "version",
         "is " + version.dump() + "; this studio reads versions 1 to " +
             std::to_string(kProjectFormatVersion));

  Project p;
  const json& w = member(j, "wearer", "", source);
  p.wearer.height_m = number(w, wearerKey(0), "wearer", source);
  p.wearer.mass_kg = number(w, wearerKey(1), "wearer", source);
  checked(source, [&] {
    p.wearer.sex = parseSex(text(w, "sex", "wearer", source));
    p.wearer.table = parseSegmentTableId(text(w, "table", "wearer", source));
    makeWearer(p.wearer);  // range checks, before anything else is read
  });

  const json& t = member(j, "task", "", source);
  using namespace load_case_param;
  p.task.elbow_flexion_rad = number(t, taskKey(kElbow), "task", source);
  p.task.tool_mass_kg = number(t, taskKey(kToolMass), "task", source);
  const json& td = member(t, taskKey(kToolDistance), "task", source);
  if (td.is_number())
    p.task.tool_distance_m = td.get<double>();
  else if (!td.is_null())
    fail(source, "task.tool_distance_m", "must be a number or null");
  const json& devices = member(t, "device_masses", "task", source);
  if (!devices.is_array()) fail(source, "task.device_masses", "must be an array");
  for (std::size_t i = 0; i < devices.size(); ++i) {
    const std::string path = "task.device_masses[" + std::to_string(i) + "]";
    p.task.device_masses.push_back({text(devices[i], "name", path, source),
                                    number(devices[i], "mass_kg", path, source),
                                    number(devices[i], "distance_m", path, source)});
  }
  // Optional on reading: projects from before it get the default task angle (120 deg).
  if (t.contains(taskKey(kTaskAngle)))
    p.task.task_angle_rad = number(t, taskKey(kTaskAngle), "task", source);
  checked(source, [&] { checkLoadCase(makeWearer(p.wearer), p.task); });

  if (auto it = j.find("mechanism"); it != j.end() && !it->is_null()) {
    ProjectMechanism m;
    m.id = text(*it, "id", "mechanism", source);
    m.preset = text(*it, "preset", "mechanism", source);
    const json& params = member(*it, "params", "mechanism", source);
    if (!params.is_object()) fail(source, "mechanism.params", "must be an object");
    for (const auto& [k, v] : params.items()) {
      if (!v.is_number()) fail(source, "mechanism.params." + k, "must be a number");
      m.params[k] = v.get<double>();
    }
    p.mechanism = std::move(m);
  }

  if (auto it = j.find("rom_design"); it != j.end()) {
    std::vector<double> values;
    for (const ParamMeta& m : rom::romDesignParams())
      values.push_back(number(*it, m.key, "rom_design", source));
    checked(source, [&] {
      p.rom_design = rom::romDesignFromValues(values);
      rom::checkRomDesign(p.rom_design);
    });
  }
  if (auto it = j.find("controller"); it != j.end() && !it->is_null()) {
    if (!it->is_object()) fail(source, "controller", "must be an object");
    for (const auto& [k, v] : it->items()) {
      if (!v.is_number()) fail(source, "controller." + k, "must be a number");
      p.controller[k] = v.get<double>();
    }
    checked(source, [&] { control::controllerSettingsFrom(p.controller); });  // keys and ranges
  }
  return p;
}

Project readProject(const std::string& path) {
  std::ifstream probe(path);
  if (!probe) throw InputError("path", "project " + path + ": cannot be opened for reading");
  return parseProject(readFile(path), path);
}

void writeProject(const std::string& path, const Project& project) {
  writeFileAtomic(path, formatProject(project));
}

}  // namespace exo::config
