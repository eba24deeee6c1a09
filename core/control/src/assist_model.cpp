#include "exo/control/assist_model.hpp"

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/common/units.hpp"

namespace exo::control {

double findSlackLimit(const AssistModel& m, double beta_rad, double lo_m, double hi_m) {
  AssistState s{lo_m, beta_rad, 0.0};
  if (m.calcSpringForce(s) != 0.0)
    throw InputError("nut_min_m", "the wire is not slack at the lowest nut travel " +
                                      formatNumber(lo_m * 1e3) + " mm (beta " +
                                      formatNumber(radToDeg(beta_rad)) + " deg)");
  s.nut_travel_m = hi_m;
  if (!(m.calcSpringForce(s) > 0.0))
    throw InputError("nut_max_m", "the wire is still slack at the highest nut travel " +
                                      formatNumber(hi_m * 1e3) + " mm");
  double lo = lo_m, hi = hi_m;
  for (int i = 0; i < 80 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    s.nut_travel_m = mid;
    (m.calcSpringForce(s) > 0.0 ? hi : lo) = mid;
  }
  return lo;
}

double findTravelForPeakTorque(const AssistModel& m, double beta_rad, double torque_Nm,
                               double lo_m, double hi_m) {
  const double pata = m.calcPata(beta_rad);
  auto tau = [&](double x) { return m.calcAssistTorque({x, beta_rad, pata}); };
  const double t_lo = tau(lo_m), t_hi = tau(hi_m);
  if (!(torque_Nm >= t_lo && torque_Nm <= t_hi))
    throw InputError("target_torque_Nm",
                     "Level torque (target_torque_Nm) = " + formatNumber(torque_Nm) +
                         " N m is not accepted: the nut's travel reaches " + formatNumber(t_lo) +
                         " to " + formatNumber(t_hi) + " N m at the PATA " +
                         formatNumber(radToDeg(pata)) + " deg");
  double lo = lo_m, hi = hi_m;
  for (int i = 0; i < 80 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tau(mid) < torque_Nm ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace exo::control
