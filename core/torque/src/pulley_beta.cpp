// beta for a target PATA by bisection (see pulley_beta.hpp). The PATA of a curve is found on a
// 0.1 deg grid and refined by a parabola through the peak's neighbours, which makes it a smooth
// enough function of beta for bisection to 1e-4 deg.

#include "exo/torque/pulley_beta.hpp"

#include <cmath>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/pulley.hpp"

namespace exo::torque {

double calcPata(const Mechanism& mech, const ParamValues& p) {
  static const std::vector<double> grid = makeUniformGrid(1801);
  const Curve c = mech.calcCurve(p, grid);
  if (!c.valid()) throw InputError("params", mech.id() + " set is invalid: " + c.invalid_reason);
  const CurvePeak pk = findCurvePeak(c);
  if (!(pk.torque_Nm > 0.0))
    throw InputError("params", mech.id() + " gives no positive torque (free mode?): no PATA");
  return pk.angle_rad;
}

BetaSolution solveBetaForPata(const Mechanism& mech, const ParamValues& p, double task_rad) {
  checkParam(loadCaseParams()[load_case_param::kTaskAngle], task_rad);  // the one task metadata
  const std::size_t ib = mech.indexOf("beta");
  const double lo_beta = mech.params()[ib].min_value;  // -30 deg: highest PATA
  const double hi_beta = mech.params()[ib].max_value;  // +30 deg: lowest PATA
  ParamValues q = p;
  const auto pataAt = [&](double beta) {
    q[ib] = beta;
    return calcPata(mech, q);
  };
  BetaSolution s;
  s.reach_hi_rad = pataAt(lo_beta);
  s.reach_lo_rad = pataAt(hi_beta);
  if (task_rad < s.reach_lo_rad - 1e-9 || task_rad > s.reach_hi_rad + 1e-9)
    throw InputError("task_deg",
                     "task angle " + formatNumber(radToDeg(task_rad), 5) +
                         " deg cannot be reached: beta from -30 to +30 deg puts the PATA between " +
                         formatFixed(radToDeg(s.reach_lo_rad), 1) + " and " +
                         formatFixed(radToDeg(s.reach_hi_rad), 1) + " deg");
  double a = lo_beta, b = hi_beta;  // PATA(a) >= task >= PATA(b)
  while (b - a > degToRad(1e-4)) {
    const double mid = 0.5 * (a + b);
    (pataAt(mid) > task_rad ? a : b) = mid;
    ++s.iterations;
  }
  s.beta_rad = 0.5 * (a + b);
  s.pata_rad = pataAt(s.beta_rad);
  return s;
}

}  // namespace exo::torque
