#pragma once
// The ROM map: every wearer pose of a (theta_h, theta_s) grid checked against the exoskeleton
// (coupling.hpp), and its envelope max theta_s,user(theta_h,user) (seed 001, Fig. 5: "the area
// below each set of curves is the corresponding ROM"). Angles in rad.

#include <cstdint>
#include <vector>

#include "exo/common/csv.hpp"
#include "exo/common/param.hpp"
#include "exo/common/progress.hpp"
#include "exo/common/units.hpp"
#include "exo/rom/coupling.hpp"

namespace exo::rom {

/// The wearer-angle grid: theta_h from h_min to h_max, theta_s from s_min to s_max, both with
/// the same step (rad). Default: theta_h -90..90 deg, theta_s 0..180 deg at 1 deg (181 x 181).
struct RomGrid {
  double h_min_rad = degToRad(-90.0);
  double h_max_rad = degToRad(90.0);
  double s_min_rad = 0.0;
  double s_max_rad = kPi;
  double step_rad = degToRad(1.0);
  int countH() const;  ///< samples along theta_h
  int countS() const;  ///< samples along theta_s
};

/// The map steps makeRomGrid and calcRomMap accept (deg).
inline constexpr double kRomStepMinDeg = 0.25, kRomStepMaxDeg = 10.0;

/// Metadata of the map step (key "step_rad", 0.25-10 deg, default 1 deg): the ROM view's "Map
/// step" editor and the CLI's `rom --step-deg` (D-ROM-13).
const ParamMeta& romMapStepParam();

/// The default grid with `step_rad`; throws InputError ("step_deg") unless 0.25-10 deg.
RomGrid makeRomGrid(double step_rad);

/// The map for one design. Cells are stored theta_h-major: index ih * countS() + is.
struct RomMap {
  RomGrid grid;
  std::vector<double> h_rad;                 ///< theta_h,user samples (rad)
  std::vector<double> s_rad;                 ///< theta_s,user samples (rad)
  std::vector<RomCell> cells;                ///< outcome per pose
  std::vector<double> exo_h_rad;             ///< theta_h,exo that follows each pose (rad)
  std::vector<double> exo_s_rad;             ///< theta_s,exo that follows each pose (rad)
  std::vector<double> slip_m;                ///< sleeve slide along the arm per pose (m)
  std::vector<double> envelope_s_rad;        ///< per theta_h: highest theta_s of the free run that
                                             ///< starts at the lowest free pose (rad)
  std::vector<std::uint8_t> envelope_valid;  ///< per theta_h: 1 when the column has a free pose
  double free_fraction = 0;                  ///< free cells / all cells
  double max_abs_slip_free_m = 0;            ///< largest |slip| over the free cells (m)

  std::size_t index(int ih, int is) const;
  RomCell at(int ih, int is) const { return cells[index(ih, is)]; }
};

/// The map on `grid`. Validates design and limits (InputError).
/// `progress` hears after each theta_h column and may cancel (exo::Cancelled).
RomMap calcRomMap(const RomDesign& design, const ExoJointLimits& limits, const RomGrid& grid,
                  const Progress& progress = {});

/// The same into `out`, reusing its storage: no allocation once `out` has held a map of this
/// grid size (for recomputing while a design slider moves).
void calcRomMapInto(const RomDesign& design, const ExoJointLimits& limits, const RomGrid& grid,
                    RomMap& out, const Progress& progress = {});

/// The envelope as `exostudio-cli rom --csv` writes it and the ROM view exports it:
/// theta_h_deg, theta_s_max_deg (degrees rounded to 1e-6), the columns with a free pose only.
CsvTable makeRomEnvelopeTable(const RomMap& map);

}  // namespace exo::rom
