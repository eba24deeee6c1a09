#pragma once
// When an assist fraction exists: the one rule (D-ONE-17), for one angle and, in
// calcAssistFraction (metrics.hpp), for every sample of a curve. tau / tau_load is taken only
// where the load is more than 1 % of the wearer's largest load: near 0 and 180 deg the arm's
// load goes to zero and a fraction of an almost-zero load means nothing.

#include <optional>

namespace exo::torque {

/// Share of the load that must be exceeded for a fraction to exist (1 % of the peak load).
inline constexpr double kAssistFractionMinLoadShare = 0.01;

/// tau / tau_load (N m / N m) at one angle, or nullopt when `load_Nm` is not above 1 % of
/// `peak_load_Nm` (the largest load of the same wearer and task) or not positive.
std::optional<double> calcAssistFractionAt(double torque_Nm, double load_Nm, double peak_load_Nm);

}  // namespace exo::torque
