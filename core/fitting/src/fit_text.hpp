#pragma once
// Internal: the warnings and the plain-language summary of a fit (SPEC 9), in the words the
// page, the report and the CLI all show.

#include <string>
#include <vector>

#include "exo/fitting/fit.hpp"

namespace exo::fitting {

/// The task angle is out of the rail's reach: beta is left at the rail's end `beta_rad`.
FitWarning unreachableTaskWarning(double task_rad, double beta_rad);
/// The refusal of a task above the safety limit seen from the wearer.
std::string safetyLimitRefusal(double task_rad, double wearer_limit_rad);
/// Appends every warning that applies to the fitted device `f` (after its results).
void addWarnings(const FitRequest& request, DeviceFit& f);
/// Three to five sentences for the wearer.
std::vector<std::string> writeSummary(const FitRequest& request, const DeviceFit& f);

}  // namespace exo::fitting
