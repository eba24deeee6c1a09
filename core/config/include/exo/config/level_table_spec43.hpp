#pragma once
// TEMPORARY torque model for the level table: the closed-form relations of SPEC 4.3.
// The lead replaces this file by core/torque's motorised generator at merge; the export and the
// file format only see LevelTable (level_table.hpp), so nothing else changes.

#include "exo/anthropometry/wearer.hpp"
#include "exo/config/level_table.hpp"
#include "exo/common/units.hpp"

namespace exo::config {

/// Constants of SPEC 4.3 (seed 002). SI units.
struct Spec43Params {
  double spring_stiffness_N_per_m = 12000.0;  ///< K, parallel spring group (12 N/mm)
  double wire_preload_m = 0.005;              ///< l_0, keeps the wire taut (5 mm)
  double force_arm_m = 0.020;                 ///< r, force arm at the PATA (m). ASSUMPTION: not
                                              ///< given in seed 002; 20 mm = r_1 of seed 001
  double rail_distance_m = 0.040;             ///< r_2, joint to guide rail (40 mm, seed 001)
  double pulley_radius_m = 0.007;             ///< R_2 = R_3 (7 mm)
  double level_step_m = 0.006;                ///< nut travel between levels (6 mm = 6 turns)
  double wire_slack_m = 0.002;                ///< free mode: nut this far past slack. ASSUMPTION
  double pata_at_zero_beta_rad = degToRad(120.0);  ///< theta_0 + alpha = 80 + 40 deg (SPEC 4.2)
  Drive drive;
};

/// PATA for a rail angle: PATA = theta_0 + alpha - beta (SPEC 4.2 with k = 1).
double calcPataForBetaSpec43(const Spec43Params& p, double beta_rad);
/// The rail angle that puts the PATA at `pata_rad` (the inverse of the above).
double calcBetaForPataSpec43(const Spec43Params& p, double pata_rad);

/// The level table for a low-level torque `low_torque_Nm` and rail angle `beta_rad`
/// (InputError when beta is outside [-30, 30] deg or a parameter is not positive).
LevelTable calcLevelTableSpec43(const Spec43Params& p, double low_torque_Nm, double beta_rad);

/// The same with the low level at 0.5 tau_load(90 deg) of `wearer` (exo::calcTargetTorque).
LevelTable calcLevelTableSpec43(const Spec43Params& p, const Wearer& wearer, double beta_rad);

}  // namespace exo::config
