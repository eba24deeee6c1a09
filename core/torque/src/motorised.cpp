// The motorised generator of HIT-SASE (seed 002, SPEC 4.3), built on the HIT-POSE rope.
//
// Same rope path as the passive device (pulley_geometry.cpp), except that after the moving
// pulley (seed 001's pulley 3, seed 002's "pulley 2") the rope crosses on the inner tangent to a
// fixed direction-changing pulley that touches it at beta = -30 deg (RopeExit::FixedPulley). A
// ball-screw nut driven by the motor does two strokes:
//
//  1. Set PATA (mode -1): it pushes the adjustment rod, which slides the moving pulley along the
//     rail by d = r2 (tan 30 deg + tan beta) (eq. 1; the paper's two cases for beta <= 0 and
//     beta > 0 are this one formula) with nut travel x_n = -d / tan(delta) (eq. 2); a ratchet
//     then holds the rod. The inner tangent grows to l_p = sqrt(d_c^2 - (R2 + R3)^2),
//     d_c = d + R2 + R3 (eq. 3-4): the rope length the slide has already taken up.
//  2. Level: it pulls the wire. At the reference angle theta_r, where the force arm L_exo is
//     largest ("r: force arm at the PATA"), the spring extension is x_n + l_0 + l_p (eq. 9), so
//     the low level, which must give tau = 0.5 tau_load(90 deg) of this wearer (eq. 6-7), needs
//         x_n = tau / (r K) - l_0 - l_p,
//     and the spindle angle is theta_m = (2 pi / p) x_n. The paper prints (p / 2 pi)(...), which
//     has the wrong units: SPEC 4.3's correction (D-TORQUE-B-6). The motor turns 333 theta_m.
//     Medium and high add 6 mm of nut travel each (6 spindle turns).
//
// Away from theta_r the extension follows the rope: dL(theta) = L_A'B'(theta) - L_A'B'(theta_r)
// + x_n + l_0 + l_p, F_s = K max(dL, 0), tau = F_s L_exo, E = 1/2 K max(dL, 0)^2, exactly as in
// pulley.cpp. Because eq. 9 fixes the force at theta_r, the curve's true maximum lies a little
// before theta_r (where the spring is longer) and exceeds tau by a fraction of a per cent
// (D-TORQUE-B-5; pinned by the table III test).
//
// Free mode (level 0): the nut releases the wire; the spring pulls nothing at any angle, so the
// torque and the stored energy are zero everywhere. (The paper measures 0.73 N of friction-like
// resistance; no friction is modelled.)

#include "exo/torque/motorised.hpp"

#include <algorithm>
#include <cmath>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/format.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/pulley.hpp"
#include "motorised_setting.hpp"

namespace exo::torque {
namespace {

/// Low-level torque of the default: the paper's fixed-assistance reference wearer, 1.70 m and
/// 70 kg (seed 002, section IV), with the studio's wearer model.
double defaultTauLow() {
  static const double tau =
      calcAssistTarget(makeWearer({1.70, 70.0, Sex::Male, SegmentTableId::Winter2009}));
  return tau;
}

std::vector<ParamMeta> makeMotorisedParams() {
  std::vector<ParamMeta> m = {
      {"k", "Spring stiffness", "K", units::newtonPerMm(), 12000.0, 1000.0, 40000.0, 500.0, 1,
       "Stiffness of the parallel spring group (12 N/mm, as in HIT-POSE)"},
      {"l0", "Initial tension length", "l_0", units::millimetre(), 0.005, 0.0, 0.030, 0.0005, 1,
       "Spring extension at nut travel zero"},
      // delta and travel_max are not in the papers: docs/decisions.md D-TORQUE-B-9.
      {"delta", "Parallelogram base angle", "delta", units::degree(), degToRad(45.0),
       degToRad(20.0), degToRad(70.0), degToRad(1.0), 0,
       "Base angle of the adjustment parallelogram: nut travel x_n = -d / tan(delta)"},
      {"tau_low", "Low-level torque", "tau", units::newtonMetre(), defaultTauLow(), 0.5, 30.0, 0.05,
       2, "Peak torque of level 1: half the wearer's load torque at 90 deg"},
      {"level", "Assistance level", "level", units::dimensionless(), 1.0, 0.0, 3.0, 1.0, 0,
       "0 free mode, 1 low, 2 medium (+6 mm nut travel), 3 high (+12 mm)"},
      {"travel_max", "Spring travel", "dL_max", units::millimetre(), 0.100, 0.020, 0.300, 0.001, 0,
       "Largest extension the spring group allows; beyond it the set is invalid"},
  };
  const std::vector<ParamMeta> rope = ropeGeometryParams(RopeExit::FixedPulley);  // shared ranges
  m.insert(m.begin() + kRopeGeometryFirst, rope.begin(), rope.end());
  return m;
}

}  // namespace

PulleyGeometry motorisedGeometryOf(const ParamValues& p) {
  static_assert(motorised_param::kR1 == kRopeGeometryFirst &&
                motorised_param::kRadius == kRopeGeometryFirst + 5);
  return ropeGeometryOf(p, RopeExit::FixedPulley);
}

std::string MotorisedMechanism::title() const {
  return "Motorised pulley generator with levels and free mode (Tian et al. 2025, HIT-SASE)";
}

const std::vector<ParamMeta>& MotorisedMechanism::params() const {
  static const std::vector<ParamMeta> metas = makeMotorisedParams();
  return metas;
}

Curve MotorisedMechanism::calcCurve(const ParamValues& p,
                                    const std::vector<double>& theta_rad) const {
  using namespace motorised_param;
  Curve bad;
  bad.theta_rad = theta_rad;
  if (std::string why = detail::motorisedRangeProblem(*this, p); !why.empty()) {
    bad.invalid_reason = why;
    return bad;
  }
  const detail::Setting s = detail::calcSetting(p);
  if (!s.invalid_reason.empty()) {
    bad.invalid_reason = s.invalid_reason;
    return bad;
  }
  const int level = static_cast<int>(std::lround(p[kLevel]));
  RopeSpring spring;
  spring.stiffness_N_per_m = p[kK];
  spring.length_ref_m = s.length_ref_m;
  spring.travel_max_m = p[kTravel];
  if (level == 0) {
    // Free mode: the geometry must still exist; the torque and energy are zero everywhere.
    spring.stiffness_N_per_m = 0.0;
    spring.offset_m = 0.0;
  } else {
    spring.offset_m = detail::levelNut(s, level) + p[kL0] + s.inner_tangent_m;
  }
  return calcRopeCurve(s.geometry, spring, theta_rad);
}

std::string MotorisedMechanism::findParamsProblem(const ParamValues& p) const {
  return calcCurve(p, makeUniformGrid(361)).invalid_reason;
}

std::optional<double> MotorisedMechanism::calcCriticalAngle(const ParamValues& p) const {
  if (!detail::motorisedRangeProblem(*this, p).empty()) return std::nullopt;
  return calcBarLeaveAngle(motorisedGeometryOf(p));
}

}  // namespace exo::torque
