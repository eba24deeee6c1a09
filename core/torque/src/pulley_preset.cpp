// TEMPORARY reader of torque-b's two presets; see pulley_preset.hpp (replaced at merge).

#include "exo/torque/pulley_preset.hpp"

#include <nlohmann/json.hpp>

#include "exo/common/atomic_file.hpp"
#include "exo/common/check.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"

namespace exo::torque {

const char* ropePresetNames() { return "pulley_hit_pose, motorised_hit_sase"; }

RopePreset readRopePreset(const std::string& asset_dir, const std::string& name) {
  if (name != "pulley_hit_pose" && name != "motorised_hit_sase")
    throw InputError("preset", "unknown preset '" + name + "': expected one of " +
                                   ropePresetNames());
  const std::string path = asset_dir + "/presets/" + name + ".json";
  std::string text;
  try {
    text = readFile(path);
  } catch (const std::exception& e) {
    throw InputError("preset", "preset '" + name + "' cannot be read: " + e.what());
  }
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw InputError("preset", "preset file " + path + " is not a JSON object");
  RopePreset p;
  p.name = name;
  const std::string mech = j.value("mechanism", std::string());
  if (mech == "pulley")
    p.mechanism = std::make_unique<PulleyMechanism>();
  else if (mech == "motorised")
    p.mechanism = std::make_unique<MotorisedMechanism>();
  else
    throw InputError("preset", "preset " + path + ": mechanism '" + mech +
                                   "' is not pulley or motorised");
  p.title = j.value("title", p.mechanism->title());
  p.params = p.mechanism->defaults();
  const auto it = j.find("params");
  if (it == j.end() || !it->is_object())
    throw InputError("preset", "preset " + path + " has no \"params\" object");
  for (const auto& [key, value] : it->items()) {
    if (!value.is_number())
      throw InputError(key, "preset " + path + ": parameter '" + key + "' is not a number");
    const std::size_t i = p.mechanism->indexOf(key);
    const double v = value.get<double>();
    checkParam(p.mechanism->params()[i], v);
    p.params[i] = v;
  }
  if (const std::string why = p.mechanism->checkParams(p.params); !why.empty())
    throw InputError("preset", "preset " + path + " is invalid: " + why);
  return p;
}

}  // namespace exo::torque
