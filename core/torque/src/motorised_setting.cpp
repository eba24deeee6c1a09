// The motorised generator's per-set quantities (motorised_setting.hpp): the PATA fixed point
// of seed 002 eq. 9 (D-TORQUE-B-5) and the level strokes.

#include "motorised_setting.hpp"

#include <cmath>
#include <vector>

#include "exo/common/format.hpp"
#include "exo/torque/pulley.hpp"

namespace exo::torque::detail {

std::string motorisedRangeProblem(const Mechanism& m, const ParamValues& p) {
  if (std::string why = findRangeProblem(m, p); !why.empty()) return why;
  const double level = p[motorised_param::kLevel];
  if (level != std::round(level))
    return "Assistance level (level) = " + formatNumber(level) +
           " is not accepted: expected 0, 1, 2 or 3";
  return {};
}

Setting calcSetting(const ParamValues& p) {
  using namespace motorised_param;
  Setting s;
  s.geometry = motorisedGeometryOf(p);
  if (std::string why = findPulleyLayoutProblem(s.geometry); !why.empty()) {
    s.invalid_reason = why;
    return s;
  }
  const RopeSolver solver(s.geometry);
  // D-TORQUE-B-5: r is the force arm at the PATA of the low level itself. With the extension
  // fixed to e* = tau / (K L_exo(theta*)) at theta*, tau(theta) = K (L(theta) - L(theta*) + e*)
  // L_exo(theta) is stationary at theta* when e* L_exo'(theta*) = L_exo(theta*)^2 (dL/dtheta =
  // -L_exo), i.e. g(theta) = L_exo' - K L_exo^3 / tau = 0. g < 0 at the force arm's maximum and
  // > 0 where L_exo rises steeply after the rope leaves the bar: the root between is the PATA.
  const double K = p[kK];
  const double tau_low = p[kTauLow];
  const auto arm = [&solver](double t) {
    const RopeState st = solver.at(t);
    return st.valid() ? st.moment_arm_m : -1.0;
  };
  const auto g = [&](double t) {
    const double h = 1e-7;  // central difference of a C1 function: error ~h^2, far below 1e-9
    const double d = (arm(t + h) - arm(t - h)) / (2.0 * h);
    const double m = arm(t);
    return d - K * m * m * m / tau_low;
  };
  const double step = degToRad(2.0);
  const int n = static_cast<int>(kPulleyThetaMax / step);
  int k_max = 0;
  double m_max = -1.0;
  std::vector<char> on_bar(static_cast<std::size_t>(n + 1), 0);
  for (int k = 0; k <= n; ++k) {
    const RopeState st = solver.at(k * step);
    if (!st.valid()) {
      s.invalid_reason = "at theta = " + formatNumber(2.0 * k, 5) + " deg: " + st.invalid_reason;
      return s;
    }
    on_bar[static_cast<std::size_t>(k)] = st.on_bar ? 1 : 0;
    if (st.moment_arm_m > m_max) m_max = st.moment_arm_m, k_max = k;
  }
  if (m_max <= 0.0) {
    s.invalid_reason = "no positive force arm on [0, 170 deg]";
    return s;
  }
  int k_lo = -1;
  for (int k = k_max - 1; k >= 1 && !on_bar[static_cast<std::size_t>(k - 1)]; --k)
    if (g(k * step) > 0.0) {
      k_lo = k;
      break;
    }
  if (k_lo < 0) {
    s.invalid_reason = "the low level has no torque peak after the rope leaves the bar";
    return s;
  }
  double lo = k_lo * step, hi = k_max * step;
  while (hi - lo > 1e-10) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > 0.0 ? lo : hi) = mid;
  }
  const double theta_ref = 0.5 * (lo + hi);
  const RopeState ref = solver.at(theta_ref);
  s.arm = {theta_ref, ref.moment_arm_m};
  s.length_ref_m = ref.length_m;
  s.inner_tangent_m = ref.exit_length_m;  // = calcInnerTangent(d, R) (tested)
  s.low_nut_m = calcLowLevelNutTravel(p[kTauLow], s.arm.arm_m, K, p[kL0], s.inner_tangent_m);
  return s;
}

double levelNut(const Setting& s, int level) {
  return s.low_nut_m + kLevelStep_m * static_cast<double>(level - 1);
}

}  // namespace exo::torque::detail
