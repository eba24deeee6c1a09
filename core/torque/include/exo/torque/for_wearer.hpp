#pragma once
// What a mechanism's parameters take from the wearer: the one rule every front end applies
// (the studio's document, `exostudio-cli curve`, `population`, `solve-beta`, `fit`,
// `preview`, `export`, core/control and core/config), so the two front ends plot the same curve
// for the same wearer.
//
// Today one rule exists: the semi-active device's low level is tau_low = 0.5 tau_load(90 deg)
// of the wearer, straight arm, no tool (seed 002 eq. 7, SPEC 4.3). The passive generators take
// nothing from the wearer.

#include <optional>
#include <string>
#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "exo/torque/mechanism.hpp"

namespace exo::torque {

/// A MotorisedMechanism set with tau_low = calcAssistTarget(wearer, target): seed 002's
/// 0.5 tau_load(90 deg) by default, or the same rule with the tool (the fitter's choice).
/// InputError when `values` has the wrong size, or the target leaves tau_low's range.
ParamValues motorisedSetForWearer(const Wearer& wearer, ParamValues values,
                                  const AssistTarget& target = {});

/// `values` of the mechanism `mechanism_id` for `wearer`: motorisedSetForWearer for
/// "motorised", `values` unchanged for every other mechanism.
ParamValues setForWearer(const std::string& mechanism_id, const Wearer& wearer, ParamValues values,
                         const AssistTarget& target = {});

/// The keys of `mechanism_id`'s parameters that setForWearer replaces ("tau_low" for the
/// motorised generator): editors show them read-only, flags refuse them.
std::vector<std::string> wearerDerivedKeys(const std::string& mechanism_id);

/// The stature range the device built on `mechanism_id` was made for, where its paper states
/// one: the spring-cam is seed 000's Bowden-cable device (1.65-1.85 m). Seed 001 states none
/// for HIT-POSE; seed 002 fits HIT-SASE by back length and shoulder width, not by stature.
std::optional<FitRange> fitRangeFor(const std::string& mechanism_id);

/// A warning about the wearer for the device in use: a code for programs, a sentence for people.
struct WearerWarning {
  std::string code;  ///< "outside_fit_range"
  std::string text;  ///< names the field, the value and the range
};

/// The warnings about `spec` for the device built on `mechanism_id` (empty: none). The one
/// source the studio's wearer panel, its summary and the CLI ask.
std::vector<WearerWarning> findWearerWarnings(const WearerSpec& spec,
                                              const std::string& mechanism_id);

}  // namespace exo::torque
