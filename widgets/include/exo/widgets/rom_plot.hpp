#pragma once
// What the range-of-motion view draws: the simulated envelope max theta_s(theta_h), the
// sagittal ROM measured with HIT-POSE (seed 001) and the wearer's safety limit. One place for the
// studio's ROM view and `exostudio-cli rom --plot`, so both show the same plot.

#include "exo/rom/rom_map.hpp"
#include "exo/rom/torque_limits.hpp"
#include "exo/widgets/curve_plot.hpp"

namespace exo::widgets {

/// Titles the plot and sets its axes (theta_h -90 to 90 deg against theta_s).
void setupRomPlot(CurvePlot& plot);

/// Draws the envelope of `map` with the measured ROM and the safety limit of `safety`.
void showRom(CurvePlot& plot, const rom::RomMap& map, const rom::SafetyCheck& safety);

/// Removes what showRom drew but the measured line (an invalid design).
void clearRom(CurvePlot& plot);

}  // namespace exo::widgets
