#include "exo/torque/population.hpp"

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"

#include <algorithm>
#include <cmath>

namespace exo::torque {

const std::vector<ParamMeta>& populationParams() {
  static const std::vector<ParamMeta> metas = {
      {"band_lo", "Band from", "f_lo", units::percent(), 0.30, 0.0, 10.0, 0.05, 0,
       "Least assist, as a fraction of each wearer's load at the task angle, that fits"},
      {"band_hi", "Band to", "f_hi", units::percent(), 0.70, 0.0, 10.0, 0.05, 0,
       "Most assist, as a fraction of each wearer's load at the task angle, that fits"},
  };
  return metas;
}

const std::vector<ParamMeta>& populationGridParams() {
  static const std::vector<ParamMeta> metas = {
      {"height_step_m", "Stature step", "dH", units::millimetre(), 0.05, 0.001, 0.5, 0.005, 0,
       "Distance between two statures of the grid (1.50-2.00 m)"},
      {"mass_step_kg", "Mass step", "dm", units::kilogram(), 5.0, 0.1, 75.0, 0.5, 1,
       "Distance between two body masses of the grid (45-120 kg)"},
  };
  return metas;
}

PopulationGrid makePopulationGrid(double height_step_m, double mass_step_kg) {
  const auto& gp = populationGridParams();
  checkParam(gp[0], height_step_m);
  checkParam(gp[1], mass_step_kg);
  PopulationGrid g;
  // Samples from the low edge while inside the span; 1e-9 of a step forgives the rounding of
  // a step that divides it (0.05 m into 0.50 m is 9.999999999999998 steps).
  auto count = [](double lo, double hi, double step) {
    return static_cast<int>(std::floor((hi - lo) / step + 1e-9)) + 1;
  };
  g.height_count = count(g.height_min_m, g.height_max_m, height_step_m);
  g.mass_count = count(g.mass_min_kg, g.mass_max_kg, mass_step_kg);
  // Never past the span's edge by a rounding (1.5 + 500 * 0.001 is 2.0000000000000004).
  g.height_max_m = std::min(g.height_max_m, g.height_min_m + height_step_m * (g.height_count - 1));
  g.mass_max_kg = std::min(g.mass_max_kg, g.mass_min_kg + mass_step_kg * (g.mass_count - 1));
  return g;
}

PopulationResult calcPopulation(const Mechanism& mech, const ParamValues& p,
                                const PopulationGrid& grid, double band_lo, double band_hi,
                                const Progress& progress) {
  // The task angle is the project's, with its one metadata (D-ONE-10).
  checkParam(loadCaseParams()[load_case_param::kTaskAngle], grid.load.task_angle_rad);
  const double task_rad = grid.load.task_angle_rad;
  requireInRange("Band lower edge", "band_lo_percent", band_lo * 100.0, 0.0, 1000.0, "%");
  requireInRange("Band upper edge", "band_hi_percent", band_hi * 100.0, band_lo * 100.0, 1000.0,
                 "%");
  requireInRange("Stature grid size", "height_count", grid.height_count, 1, kPopulationGridMax, "");
  requireInRange("Mass grid size", "mass_count", grid.mass_count, 1, kPopulationGridMax, "");
  const Curve c = mech.calcCurve(p, {task_rad});
  if (!c.valid()) throw InputError("params", c.invalid_reason);
  PopulationResult out;
  out.task_rad = task_rad;
  out.assist_Nm = c.torque_Nm[0];
  out.band_lo = band_lo;
  out.band_hi = band_hi;
  auto at = [](double lo, double hi, int n, int i) {
    return n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
  };
  out.cells.reserve(grid.sexes.size() * static_cast<std::size_t>(grid.height_count) *
                    static_cast<std::size_t>(grid.mass_count));
  const double rows = static_cast<double>(grid.sexes.size()) * grid.height_count;
  double rows_done = 0.0;
  for (Sex sex : grid.sexes) {
    for (int ih = 0; ih < grid.height_count; ++ih) {
      for (int im = 0; im < grid.mass_count; ++im) {
        WearerSpec spec;
        spec.height_m = at(grid.height_min_m, grid.height_max_m, grid.height_count, ih);
        spec.mass_kg = at(grid.mass_min_kg, grid.mass_max_kg, grid.mass_count, im);
        spec.sex = sex;
        spec.table = grid.table;
        const Wearer w = makeWearer(spec);
        PopulationCell cell;
        cell.height_m = spec.height_m;
        cell.mass_kg = spec.mass_kg;
        cell.sex = sex;
        cell.load_Nm = calcLoadTorque(w, grid.load, task_rad);
        cell.fraction = cell.load_Nm > 0.0 ? out.assist_Nm / cell.load_Nm : 0.0;
        cell.inside = cell.load_Nm > 0.0 && cell.fraction >= band_lo && cell.fraction <= band_hi;
        out.inside_count += cell.inside ? 1 : 0;
        out.cells.push_back(cell);
      }
      progress.step(++rows_done / rows);
    }
  }
  return out;
}

}  // namespace exo::torque
