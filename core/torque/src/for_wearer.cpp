// The parameters a mechanism takes from the wearer (for_wearer.hpp).

#include "exo/torque/for_wearer.hpp"

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/torque/mechanism_info.hpp"
#include "exo/torque/motorised.hpp"

namespace exo::torque {

ParamValues motorisedSetForWearer(const Wearer& wearer, ParamValues values,
                                  const AssistTarget& target) {
  using namespace motorised_param;
  if (values.size() != kCount)
    throw InputError("params", "the motorised model takes " + std::to_string(kCount) +
                                   " parameter values, got " + std::to_string(values.size()));
  // seed 002 eq. 7: kAssistShare of tau_load(90 deg); with the tool when the fitter chose it
  // (D-FIT-4) and the device's parts on the arm (D-PART-8)
  const double tau_low = calcAssistTarget(wearer, target);
  if (isArmOnlyTarget(target)) {  // seed 002 as published: set as is, as it always was
    values[kTauLow] = tau_low;
    return values;
  }
  const MotorisedMechanism mech;
  return setParam(mech, std::move(values), "tau_low", tau_low);
}

ParamValues setForWearer(const std::string& mechanism_id, const Wearer& wearer, ParamValues values,
                         const AssistTarget& target) {
  // No generator (a project without one, the load alone): nothing follows the wearer.
  const MechanismInfo* info = findMechanismInfo(mechanism_id);
  return info && info->for_wearer ? info->for_wearer(wearer, std::move(values), target) : values;
}

std::vector<std::string> wearerDerivedKeys(const std::string& mechanism_id) {
  const MechanismInfo* info = findMechanismInfo(mechanism_id);
  return info ? info->wearer_keys : std::vector<std::string>{};
}

std::optional<FitRange> fitRangeFor(const std::string& mechanism_id) {
  const MechanismInfo* info = findMechanismInfo(mechanism_id);
  return info ? info->fit_range : std::nullopt;
}

std::vector<WearerWarning> findWearerWarnings(const WearerSpec& spec,
                                              const std::string& mechanism_id) {
  std::vector<WearerWarning> out;
  if (const auto range = fitRangeFor(mechanism_id))
    for (std::string& text : findFitWarnings(spec, *range))
      out.push_back({"outside_fit_range", std::move(text)});
  return out;
}

}  // namespace exo::torque
