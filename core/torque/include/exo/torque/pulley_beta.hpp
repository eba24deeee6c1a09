#pragma once
// Inverse design for the rope generators: the pulley angle beta that puts the peak assistive
// torque angle (PATA) at a task angle (seed 001 Fig. 8, seed 002 mode -1). PATA falls
// monotonically as beta rises (tested), so the solution is unique when it exists.

#include "exo/torque/mechanism.hpp"

namespace exo::torque {

/// PATA (rad) of `p`: the peak of the curve on a 0.1 deg grid, refined by a parabola.
/// InputError when the set is invalid or has no positive torque (free mode).
double calcPata(const Mechanism& mech, const ParamValues& p);

struct BetaSolution {
  double beta_rad = 0.0;      ///< beta giving the task angle as PATA
  double pata_rad = 0.0;      ///< PATA reached with it (within 0.01 deg of the task)
  double reach_lo_rad = 0.0;  ///< smallest reachable PATA (beta = +30 deg)
  double reach_hi_rad = 0.0;  ///< largest reachable PATA (beta = -30 deg)
  int iterations = 0;         ///< bisection steps
};

/// The beta in [-30, 30] deg of `mech` ("pulley" or "motorised", which have a "beta"
/// parameter), all other parameters from `p`, whose PATA is `task_rad`. Throws InputError
/// (field "task_deg") naming the reachable range when the task angle is outside it.
BetaSolution solveBetaForPata(const Mechanism& mech, const ParamValues& p, double task_rad);

}  // namespace exo::torque
