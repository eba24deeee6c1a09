#pragma once
// The studio's torque view drawn by `curve --plot` and `load --plot`: a project of the command's
// inputs goes through project::Results, the studio's own computation, and widgets::showLoad /
// showAssist fill a CurvePlot built offscreen, so the file shows what the studio would.

#include "exo/anthropometry/arm_load.hpp"
#include "exo/anthropometry/wearer.hpp"
#include "plot_flags.hpp"
#include "preset_flags.hpp"

namespace exo::cli {

/// Draws the wearer's load for `task` and, with `device`, its assist curve into flags.path.
void plotTorqueView(const PlotFlags& flags, const WearerSpec& wearer, const LoadCase& task,
                    const Configured* device, bool json);

}  // namespace exo::cli
