#pragma once
// Every setting of the controller preview by its metadata key: the position loop (loopParams()),
// motor and drive (driveParams()) and the mode switch (modeParams()). The keys of the three
// tables are distinct, so one flat map of key -> SI value describes them all; the studio keeps
// that map in the project file.

#include <map>
#include <string>

#include "exo/control/drive.hpp"
#include "exo/control/mode_machine.hpp"
#include "exo/control/position_loop.hpp"

namespace exo::control {

struct ControllerSettings {
  LoopParams loop = defaultLoopParams();
  DriveParams drive;
  ModeParams modes;
};

/// Every field of the three tables, SI, by key.
std::map<std::string, double> toMap(const ControllerSettings& settings);

/// The defaults with `values` applied. InputError naming the key for a key that is no
/// controller setting or a value outside its metadata range.
ControllerSettings controllerSettingsFrom(const std::map<std::string, double>& values);

}  // namespace exo::control
