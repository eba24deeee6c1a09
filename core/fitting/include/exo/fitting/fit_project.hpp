#pragma once
// The fitting page on the document: the request a project asks for, and the project a fitter's
// request (and the fit it gave) makes. The page, the CLI's report and the tests use these two;
// nothing else maps the fields one by one (issue 21).

#include "exo/fitting/fit.hpp"
#include "exo/project/project_file.hpp"
#include "exo/torque/preset.hpp"

namespace exo::fitting {

/// The request of `project`: its wearer, tool mass, task angle, target choice and parts. The
/// fit measures (back length, shoulder width), which a project does not hold, are `measures`'.
FitRequest requestOf(const project::Project& project, const FitRequest& measures = {});

/// `project` with what the fitter sets: stature, mass and sex (the segment table kept), the tool
/// at the hand, the task angle and the target choice; and, given a fit without refusal and its
/// preset, the device at the fitted values (the engineer's views then show the page's setting).
project::Project withFit(project::Project project, const FitRequest& request,
                         const DeviceFit* fit = nullptr, const torque::Preset* preset = nullptr);

}  // namespace exo::fitting
