// The parameters a mechanism takes from the wearer (for_wearer.hpp).

#include "exo/torque/for_wearer.hpp"

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/torque/motorised.hpp"

namespace exo::torque {

ParamValues motorisedSetForWearer(const Wearer& wearer, ParamValues values,
                                  const AssistTarget& target) {
  using namespace motorised_param;
  if (values.size() != kCount)
    throw InputError("params", "the motorised model takes " + std::to_string(kCount) +
                                   " parameter values, got " + std::to_string(values.size()));
  // seed 002 eq. 7: 50 % of tau_load(90 deg); with the tool when the fitter chose it (D-FIT-4)
  // and the device's parts on the arm (D-PART-8)
  if (isArmOnlyTarget(target)) {
    values[kTauLow] = calcTargetTorque(wearer);
    return values;
  }
  const MotorisedMechanism mech;
  return setParam(mech, std::move(values), "tau_low", calcAssistTarget(wearer, target));
}

ParamValues setForWearer(const std::string& mechanism_id, const Wearer& wearer, ParamValues values,
                         const AssistTarget& target) {
  if (mechanism_id == "motorised") return motorisedSetForWearer(wearer, std::move(values), target);
  return values;
}

std::vector<std::string> wearerDerivedKeys(const std::string& mechanism_id) {
  if (mechanism_id == "motorised") return {"tau_low"};
  return {};
}

std::optional<FitRange> fitRangeFor(const std::string& mechanism_id) {
  if (mechanism_id == "spring_cam") return fitRangeBowdenCable();
  return std::nullopt;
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
