#include "exo/control/controller_settings.hpp"

#include <vector>

#include "exo/common/check.hpp"

namespace exo::control {

std::map<std::string, double> toMap(const ControllerSettings& s) {
  std::map<std::string, double> out;
  auto add = [&out](const std::vector<ParamMeta>& metas, const std::vector<double>& values) {
    for (std::size_t i = 0; i < metas.size(); ++i) out[metas[i].key] = values[i];
  };
  add(loopParams(), loopParamValues(s.loop));
  add(driveParams(), driveParamValues(s.drive));
  add(modeParams(), modeParamValues(s.modes));
  return out;
}

ControllerSettings controllerSettingsFrom(const std::map<std::string, double>& values) {
  ControllerSettings s;
  for (const auto& [key, value] : values) {
    // Each setter checks the value against the field's metadata (InputError naming it).
    if (setLoopParam(s.loop, key, value) || setDriveParam(s.drive, key, value) ||
        setModeParam(s.modes, key, value))
      continue;
    throw InputError(
        key, "'" + key + "' is not a controller setting (position loop, drive or mode switch)");
  }
  return s;
}

}  // namespace exo::control
