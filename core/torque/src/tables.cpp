#include "exo/torque/tables.hpp"

#include <limits>

#include "exo/common/units.hpp"
#include "exo/torque/metrics.hpp"

namespace exo::torque {

CsvTable makeCurveTable(const Curve& curve, const std::vector<double>* load_Nm) {
  std::vector<double> deg;
  deg.reserve(curve.theta_rad.size());
  for (double t : curve.theta_rad) deg.push_back(cleanDeg(t));
  CsvTable table{{"angle_deg", "torque_Nm", "energy_J"}, {deg, curve.torque_Nm, curve.energy_J}};
  if (!load_Nm) return table;
  std::vector<double> fraction;
  fraction.reserve(load_Nm->size());
  for (const auto& f : calcAssistFraction(curve, *load_Nm))
    fraction.push_back(f ? *f : std::numeric_limits<double>::quiet_NaN());
  table.header.insert(table.header.end(), {"load_Nm", "assist_fraction"});
  table.columns.push_back(*load_Nm);
  table.columns.push_back(std::move(fraction));
  return table;
}

CsvTable makePopulationTable(const PopulationResult& result) {
  CsvTable t{{"height_m", "mass_kg", "female", "load_Nm", "assist_fraction", "inside"},
             std::vector<std::vector<double>>(6)};
  for (const PopulationCell& cell : result.cells) {
    t.columns[0].push_back(cell.height_m);
    t.columns[1].push_back(cell.mass_kg);
    t.columns[2].push_back(cell.sex == Sex::Male ? 0.0 : 1.0);
    t.columns[3].push_back(cell.load_Nm);
    t.columns[4].push_back(cell.fraction);
    t.columns[5].push_back(cell.inside ? 1.0 : 0.0);
  }
  return t;
}

}  // namespace exo::torque
