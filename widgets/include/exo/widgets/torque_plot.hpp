#pragma once
// What the torque view draws, from the project's results: the wearer's load, 50 % of it, its
// peak, the device target, the task angle, and the generator's assist with its PATA. One place
// for the studio's torque view, the fitting report and `exostudio-cli curve --plot`, so the
// three show the same plot.

#include <functional>
#include <optional>

#include "exo/common/csv.hpp"
#include "exo/project/results.hpp"
#include "exo/widgets/curve_plot.hpp"

namespace exo::widgets {

/// Draws the load curves and markers of `load` and a vertical line at `task_rad` (the shoulder
/// flexion the task is held at). Leaves the plot as it was when `load.error` is set.
void showLoad(CurvePlot& plot, const project::LoadResult& load, double task_rad);

/// Draws the assist curve and its PATA, or removes them when `mech` has no curve (an error). A
/// mechanism with levels (the motorised device) also shows every other level and the free mode
/// as thinner curves ("level_0" ... ), the chosen level being the thick "assist" curve.
void showAssist(CurvePlot& plot, const project::MechanismResult& mech);

/// The torque view's readout at x degrees: the angle, the load, the assist and the assist as a
/// per cent of the load, read off the plot's own curves.
std::function<QString(double)> torqueReadout(const CurvePlot& plot);

/// The torque view's data as a table: `exostudio-cli curve --csv`'s columns with the wearer
/// (torque::makeCurveTable), or `load --csv`'s when there is no valid generator; nullopt when the
/// load is invalid too.
std::optional<CsvTable> torqueViewTable(const project::LoadResult& load,
                                        const project::MechanismResult& mech);

}  // namespace exo::widgets
