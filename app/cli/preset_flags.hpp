#pragma once
// The mechanism flags shared by curve, fit and population (header-only: the CLI build compiles
// cmd_*.cpp files plus the shared sources it lists):
//   --preset NAME|FILE.json   a preset by name from the asset directories, or a file
//   --set KEY=VALUE           override a parameter, VALUE in its DISPLAY unit (mm, deg, N/mm),
//                             repeatable (docs/decisions.md D-TORQUE-7)

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "exo/common/asset_dir.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/mechanism_info.hpp"
#include "exo/torque/preset.hpp"
#include "number_flags.hpp"

namespace exo::cli {

struct PresetFlags {
  std::string preset;
  std::vector<std::string> sets;
};

/// A preset with --set applied and validated.
struct Configured {
  torque::Preset preset;
  std::unique_ptr<torque::Mechanism> mech;
  torque::ParamValues params;
};

inline void addPresetFlags(CLI::App* cmd, PresetFlags& flags) {
  cmd->add_option("--preset", flags.preset,
                  "Preset name from the asset directory (e.g. spring_cam) or a preset .json file")
      ->required();
  cmd->add_option("--set", flags.sets,
                  "Override a parameter: KEY=VALUE with VALUE in the parameter's display unit "
                  "(mm, deg, N/mm), e.g. --set l0=25 --set k=12; repeatable. The text output of "
                  "'exostudio-cli curve' lists every key with its unit")
      ->type_name("KEY=VALUE");
}

/// With a wearer, the parameters the mechanism takes from the wearer (torque::setForWearer: the
/// motorised tau_low, under `target`: the device's parts) follow it, as in the studio; --set of
/// such a key is then refused.
inline void applyWearer(Configured& c, const std::vector<std::string>& sets, const Wearer* wearer,
                        const AssistTarget& target = {}) {
  if (!wearer) return;
  for (const std::string& key : torque::wearerDerivedKeys(c.mech->id()))
    for (const auto& s : sets)
      if (s.rfind(key + "=", 0) == 0)
        throw InputError("set",
                         "--set " + key +
                             " is not accepted with a wearer: it follows the wearer "
                             "(50 % of the arm load at 90 deg, seed 002); leave out --height and "
                             "--weight to set it by hand");
  c.params = torque::setForWearer(c.mech->id(), *wearer, c.params, target);
}

/// The preset with --set applied, then the wearer's part (applyWearer) when `wearer` is given.
inline Configured configure(const PresetFlags& flags, const Wearer* wearer = nullptr,
                            const AssistTarget& target = {}) {
  Configured c;
  c.preset = torque::findPreset(flags.preset, defaultAssetSearchPath());
  c.mech = torque::makeMechanism(c.preset.mechanism);
  c.params = c.preset.params;
  for (const auto& s : flags.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("set", "--set '" + s + "' is not KEY=VALUE");
    const std::string key = s.substr(0, eq);
    const std::size_t i = c.mech->indexOf(key);
    const ParamMeta& meta = c.mech->params()[i];
    const double display = parseNumberIn("--set " + key, s.substr(eq + 1), rangeOf(meta));
    c.params = torque::setParam(*c.mech, c.params, key, meta.unit.fromDisplay(display));
  }
  applyWearer(c, flags.sets, wearer, target);
  const std::string problem = c.mech->findParamsProblem(c.params);
  if (!problem.empty())
    throw InputError("params", "the parameter set is outside the mechanism's geometry: " + problem);
  return c;
}

/// A rope-generator preset (pulley or motorised) with its mechanism, for the commands that only
/// make sense for those (solve-beta, mechanism-svg), for `wearer` when given (applyWearer).
/// InputError for any other preset.
inline Configured loadRopePreset(const std::string& name, const Wearer* wearer = nullptr) {
  Configured c;
  c.preset = torque::findPreset(name, defaultAssetSearchPath());
  if (!torque::mechanismInfo(c.preset.mechanism).pata_by_beta)
    throw InputError("preset", "preset " + c.preset.name + " is a " + c.preset.mechanism +
                                   " mechanism: this command needs a generator whose beta places "
                                   "its peak (pulley or motorised)");
  c.mech = torque::makeMechanism(c.preset.mechanism);
  c.params = c.preset.params;
  applyWearer(c, {}, wearer);
  return c;
}

/// The parameters as JSON: [{key, label, symbol, unit, value, value_si, si_unit}].
inline nlohmann::json paramsJson(const torque::Mechanism& mech, const torque::ParamValues& p) {
  nlohmann::json a = nlohmann::json::array();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ParamMeta& m = mech.params()[i];
    a.push_back({{"key", m.key},
                 {"label", m.label},
                 {"symbol", m.symbol},
                 {"unit", m.unit.symbol},
                 {"value", m.unit.toDisplay(p[i])},
                 {"value_si", p[i]},
                 {"si_unit", m.unit.si}});
  }
  return a;
}

/// The preset inputs as JSON: {preset, mechanism, sets}.
inline nlohmann::json presetInputsJson(const PresetFlags& flags, const Configured& c) {
  return {{"preset", flags.preset}, {"mechanism", c.mech->id()}, {"sets", flags.sets}};
}

}  // namespace exo::cli
