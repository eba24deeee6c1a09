#pragma once
// Population view: for one mechanism configuration, the assist fraction tau / tau_load at the
// task angle over a grid of wearers (stature x mass x sex), and which of them fall inside a
// band of their load. The assist torque does not depend on the wearer; the load does.
// Grid defaults and the inclusive band: docs/decisions.md D-TORQUE-10.

#include <vector>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/param.hpp"
#include "exo/common/progress.hpp"
#include "exo/torque/mechanism.hpp"

namespace exo::torque {

/// Most statures and most masses a grid may have (calcPopulation's range, the CLI's flags).
inline constexpr int kPopulationGridMax = 1000;

struct PopulationGrid {
  double height_min_m = 1.50, height_max_m = 2.00;
  int height_count = 11;  ///< >= 1 (1 = height_min only)
  double mass_min_kg = 45.0, mass_max_kg = 120.0;
  int mass_count = 16;
  std::vector<Sex> sexes{Sex::Male, Sex::Female};
  SegmentTableId table = SegmentTableId::Winter2009;
  LoadCase load;  ///< posture, tool and task angle, the same for every wearer (the project's)
};

struct PopulationCell {
  double height_m = 0.0;
  double mass_kg = 0.0;
  Sex sex = Sex::Male;
  double load_Nm = 0.0;   ///< tau_load at the task angle
  double fraction = 0.0;  ///< assist / load
  bool inside = false;    ///< band_lo <= fraction <= band_hi
};

struct PopulationResult {
  double task_rad = 0.0;
  double assist_Nm = 0.0;               ///< the mechanism's torque at the task angle
  double band_lo = 0.0, band_hi = 0.0;  ///< fractions, e.g. 0.3 and 0.7
  std::vector<PopulationCell> cells;    ///< sex-major, then height, then mass
  std::size_t inside_count = 0;
};

/// Metadata of the view's own inputs, keys "band_lo" and "band_hi" (fractions of the load,
/// shown in %, 0-1000 %): the ranges calcPopulation accepts (pinned by a test), for the
/// studio's editors. The task angle is not one of them: it is the load case's, the project's
/// (loadCaseParams(), D-ONE-10).
const std::vector<ParamMeta>& populationParams();
namespace population_param {
enum : std::size_t { kBandLo, kBandHi, kCount };
}

/// Metadata of the grid's steps, keys "height_step_m" (stature step, 1-500 mm, default 50 mm:
/// the 11 statures of the default grid) and "mass_step_kg" (0.1-75 kg, default 5 kg: its 16
/// masses). The studio's "Grid" editors and the CLI's --height-step and --mass-step read it.
const std::vector<ParamMeta>& populationGridParams();

/// The default span (1.50-2.00 m by 45-120 kg) sampled every `height_step_m` and
/// `mass_step_kg`, from the low edge up; a step that does not divide the span stops at the last
/// sample inside it (height_max_m and mass_max_kg are set to that sample). InputError naming
/// the step unless it is within populationGridParams(). D-TORQUE-11.
PopulationGrid makePopulationGrid(double height_step_m, double mass_step_kg);

/// At the grid's task angle (grid.load.task_angle_rad). InputError for an invalid parameter
/// set, a load case outside loadCaseParams(), a band outside [0, 10] or with lo > hi, or a grid
/// outside the wearer model's input ranges. `progress` hears after each stature row and may
/// cancel (exo::Cancelled; no partial result leaves).
PopulationResult calcPopulation(const Mechanism& mech, const ParamValues& p,
                                const PopulationGrid& grid, double band_lo = 0.3,
                                double band_hi = 0.7, const Progress& progress = {});

}  // namespace exo::torque
