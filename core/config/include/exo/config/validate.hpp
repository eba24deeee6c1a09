#pragma once
// Physical and safety validation of a configuration (SPEC 7; docs/decisions.md
// D-CONFIG-5). Run by the export before anything is written and by the reader on the device.
// Every violated rule is reported, not just the first.

#include <string>
#include <vector>

#include "exo/common/check.hpp"
#include "exo/config/device_config.hpp"

namespace exo::config {

/// Every reason `config` is unsafe or physically impossible, each naming the field, its value
/// (display units) and the limit it breaks. Empty = acceptable. Checks:
///  - wearer inside the model's range and its stored load torque equal to the model's;
///  - each level: torque <= limits.max_assist_torque_Nm and <= max_load_fraction tau_load(90);
///    torque rising with the level; nut travel within [nut_travel_min_m, nut_travel_max_m];
///    spring extension > 0 and <= max_spring_extension_m; levels level_step_m apart; motor
///    target = the nut travel in encoder counts (+-1 count); level 1's torque = tau_low of the
///    wearer (0.5 tau_load(90 deg), +-1e-6 relative); every row's spring extension = its nut
///    travel + l_0 + one inner tangent l_p >= 0 (+-0.1 um) (docs/decisions.md D-BAD-DEV-3);
///  - free mode: wire slack (spring extension <= 0), nut travel and motor target in range;
///  - the PATA and the task angle at most limits.max_flexion_rad (itself <= 170 deg);
///  - firmware_min_version and firmware_max_version versions (version.hpp), min <= max;
///  - passive: the hinge start angle at most the flexion limit.
std::vector<std::string> validateConfig(const DeviceConfig& config);

/// Refusal of an unsafe configuration: what() lists every reason, one per line.
class UnsafeConfigError : public InputError {
 public:
  explicit UnsafeConfigError(std::vector<std::string> reasons);
  const std::vector<std::string>& reasons() const { return reasons_; }

 private:
  std::vector<std::string> reasons_;
};

}  // namespace exo::config
