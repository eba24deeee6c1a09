#pragma once
// The torque area's tables as the CLI writes them with --csv and the studio's views export them
// ("Export data as CSV"): one builder per table, so both have the same columns (issue 10).

#include <vector>

#include "exo/common/csv.hpp"
#include "exo/torque/mechanism.hpp"
#include "exo/torque/population.hpp"

namespace exo::torque {

/// `exostudio-cli curve --csv` and the torque view: angle_deg (cleanDeg), torque_Nm, energy_J;
/// with `load_Nm` (the wearer's load on the curve's grid) also load_Nm and assist_fraction
/// (calcAssistFraction; NaN, an empty cell, where it is undefined: --json's null).
CsvTable makeCurveTable(const Curve& curve, const std::vector<double>* load_Nm = nullptr);

/// `exostudio-cli population --csv` and the "Who it fits" view: one row per cell, height_m,
/// mass_kg, female (0/1), load_Nm, assist_fraction, inside (0/1).
CsvTable makePopulationTable(const PopulationResult& result);

}  // namespace exo::torque
