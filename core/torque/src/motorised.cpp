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

namespace exo::torque {
namespace {

/// Low-level torque of the default: the paper's fixed-assistance reference wearer, 1.70 m and
/// 70 kg (seed 002, section IV), with the studio's wearer model.
double defaultTauLow() {
  static const double tau = calcTargetTorque(makeWearer({1.70, 70.0, Sex::Male, SegmentTableId::Winter2009}));
  return tau;
}

std::vector<ParamMeta> makeMotorisedParams() {
  return {
      {"k", "Spring stiffness", "K", units::newtonPerMm(), 12000.0, 1000.0, 40000.0, 500.0, 1,
       "Stiffness of the parallel spring group (seed 002 eq. 9; 12 N/mm as in seed 001)"},
      {"l0", "Initial tension length", "l_0", units::millimetre(), 0.005, 0.0, 0.030, 0.0005, 1,
       "Spring extension at nut travel zero (seed 002 eq. 9)"},
      {"r1", "Pulley 1 distance", "r_1", units::millimetre(), 0.020, 0.012, 0.030, 0.0005, 1,
       "Distance from the F/E joint O to the pulley on the arm link"},
      {"r2", "Rail distance", "r_2", units::millimetre(), 0.040, 0.034, 0.060, 0.0005, 1,
       "Distance from O to the guide rail of the moving pulley"},
      {"r3", "Joint bar radius", "r_3", units::millimetre(), 0.003, 0.0015, 0.006, 0.0005, 1,
       "Radius of the sagittal F/E joint bar"},
      {"alpha", "Arm pulley hole angle", "alpha", units::degree(), degToRad(40.0),
       degToRad(20.0), degToRad(60.0), degToRad(1.0), 0,
       "Mounting-hole angle of the arm pulley (as HIT-POSE's alpha)"},
      {"beta", "Moving pulley angle", "beta", units::degree(), 0.0, degToRad(-30.0),
       degToRad(30.0), degToRad(0.5), 1,
       "Angle of the moving pulley seen from O, set by the motor for the task's PATA"},
      {"r_pulley", "Pulley radius", "R", units::millimetre(), 0.007, 0.004, 0.010, 0.0005, 1,
       "Radius R_2 = R_3 of the pulleys (7 mm, seed 002)"},
      // delta and travel_max are not in the papers: docs/decisions.md D-TORQUE-B-9.
      {"delta", "Parallelogram base angle", "delta", units::degree(), degToRad(45.0),
       degToRad(20.0), degToRad(70.0), degToRad(1.0), 0,
       "Base angle of the adjustment parallelogram: nut travel x_n = -d / tan(delta)"},
      {"tau_low", "Low-level torque", "tau", units::newtonMetre(), defaultTauLow(), 0.5, 30.0,
       0.05, 2, "Peak torque of level 1: 0.5 tau_load(90 deg) of the wearer (seed 002 eq. 7)"},
      {"level", "Assistance level", "level", units::dimensionless(), 1.0, 0.0, 3.0, 1.0, 0,
       "0 free mode, 1 low, 2 medium (+6 mm nut travel), 3 high (+12 mm)"},
      {"travel_max", "Spring travel", "dL_max", units::millimetre(), 0.100, 0.020, 0.300, 0.001,
       0, "Largest extension the spring group allows; beyond it the set is invalid"},
  };
}


// The shared range checks plus the one rule metadata cannot state: the level is a whole number.
std::string rangeProblem(const Mechanism& m, const ParamValues& p) {
  if (std::string why = findRangeProblem(m, p); !why.empty()) return why;
  const double level = p[motorised_param::kLevel];
  if (level != std::round(level))
    return "Assistance level (level) = " + formatNumber(level) +
           " is not accepted: expected 0, 1, 2 or 3";
  return {};
}

/// Everything the level stroke needs, for a valid set.
struct Setting {
  PulleyGeometry geometry;
  ForceArm arm;
  double length_ref_m = 0.0;   ///< L_A'B'(theta_r)
  double inner_tangent_m = 0.0;
  double low_nut_m = 0.0;      ///< x_n of level 1
  std::string invalid_reason;
};

Setting calcSetting(const ParamValues& p) {
  using namespace motorised_param;
  Setting s;
  s.geometry = motorisedGeometryOf(p);
  if (std::string why = checkPulleyLayout(s.geometry); !why.empty()) {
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

}  // namespace

PulleyGeometry motorisedGeometryOf(const ParamValues& p) {
  using namespace motorised_param;
  PulleyGeometry g;
  g.r1 = p[kR1];
  g.r2 = p[kR2];
  g.r3 = p[kR3];
  g.alpha = p[kAlpha];
  g.beta = p[kBeta];
  g.radius = p[kRadius];
  g.exit = RopeExit::FixedPulley;
  return g;
}

ForceArm calcForceArm(const PulleyGeometry& g) {
  const RopeSolver solver(g);
  const auto arm = [&solver](double t) {
    const RopeState st = solver.at(t);
    return st.valid() ? st.moment_arm_m : -1.0;
  };
  ForceArm best{0.0, arm(0.0)};
  const double step = degToRad(1.0);
  for (double t = step; t <= kPulleyThetaMax + 1e-12; t += step) {
    const double v = arm(t);
    if (v > best.arm_m) best = {t, v};
  }
  // Golden-section search on the bracket around the best sample.
  double lo = std::max(0.0, best.angle_rad - step);
  double hi = std::min(kPulleyThetaMax, best.angle_rad + step);
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = arm(x1), f2 = arm(x2);
  while (hi - lo > 1e-9) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = arm(x2);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = arm(x1);
    }
  }
  const double t = 0.5 * (lo + hi);
  if (arm(t) > best.arm_m) best = {t, arm(t)};
  return best;
}

double calcPulleyTravel(double r2_m, double beta_rad) {
  return r2_m * (std::tan(degToRad(30.0)) + std::tan(beta_rad));
}

double calcInnerTangent(double pulley_travel_m, double radius_m) {
  const double dc = pulley_travel_m + 2.0 * radius_m;
  return std::sqrt(std::max(0.0, dc * dc - 4.0 * radius_m * radius_m));
}

double calcLowLevelNutTravel(double tau_low_Nm, double force_arm_m, double stiffness_N_per_m,
                             double l0_m, double inner_tangent_m) {
  return tau_low_Nm / (force_arm_m * stiffness_N_per_m) - l0_m - inner_tangent_m;
}

double calcSpindleAngle(double nut_travel_m) {
  return 2.0 * kPi / kSpindlePitch_m * nut_travel_m;  // SPEC 4.3: D-TORQUE-B-6
}

double calcMotorAngle(double nut_travel_m) { return kGearRatio * calcSpindleAngle(nut_travel_m); }

std::int64_t calcEncoderCounts(double nut_travel_m) {
  // docs/decisions.md D-TORQUE-B-7: quadrature, 4 x 1024 counts per motor turn.
  const double turns = calcMotorAngle(nut_travel_m) / (2.0 * kPi);
  return std::llround(turns * kEncoderLinesPerTurn * kQuadrature);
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
  if (std::string why = rangeProblem(*this, p); !why.empty()) {
    bad.invalid_reason = why;
    return bad;
  }
  const Setting s = calcSetting(p);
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
    spring.offset_m = levelNut(s, level) + p[kL0] + s.inner_tangent_m;
  }
  return calcRopeCurve(s.geometry, spring, theta_rad);
}

std::string MotorisedMechanism::checkParams(const ParamValues& p) const {
  return calcCurve(p, makeUniformGrid(361)).invalid_reason;
}

std::optional<double> MotorisedMechanism::calcCriticalAngle(const ParamValues& p) const {
  if (!rangeProblem(*this, p).empty()) return std::nullopt;
  return calcBarLeaveAngle(motorisedGeometryOf(p));
}

LevelTable calcLevelTable(const Wearer& wearer, double beta_rad, const ParamValues& base) {
  using namespace motorised_param;
  const MotorisedMechanism mech;
  requireInRange("Moving pulley angle", "beta", radToDeg(beta_rad), -30.0, 30.0, "deg");
  ParamValues p = base;
  if (p.size() != kCount)
    throw InputError("params", "the level table needs " + std::to_string(kCount) +
                                   " motorised parameter values, got " + std::to_string(p.size()));
  LevelTable t;
  t.beta_rad = beta_rad;
  t.target_torque_Nm = calcTargetTorque(wearer);
  p[kBeta] = beta_rad;
  p = motorisedSetForWearer(wearer, p);  // the one tau_low rule (for_wearer.hpp)
  p[kLevel] = 1.0;
  if (std::string why = mech.checkParams(p); !why.empty())
    throw InputError("params", "motorised set is invalid: " + why);
  const Setting s = calcSetting(p);
  t.pulley_travel_m = calcPulleyTravel(p[kR2], beta_rad);
  t.pata_nut_travel_m = -t.pulley_travel_m / std::tan(p[kDelta]);
  t.pata_motor_angle_rad = calcMotorAngle(t.pata_nut_travel_m);
  t.pata_encoder_counts = calcEncoderCounts(t.pata_nut_travel_m);
  t.inner_tangent_m = s.inner_tangent_m;
  t.force_arm_m = s.arm.arm_m;
  t.force_arm_angle_rad = s.arm.angle_rad;

  // Level 0: the slack limit, the largest nut travel with dL <= 0 at every angle of [0, pi].
  const RopeSolver solver(s.geometry);
  double longest = -1e9;
  for (double a : makeUniformGrid(721)) longest = std::max(longest, solver.at(a).length_m);
  const double free_nut = -(longest - s.length_ref_m) - p[kL0] - s.inner_tangent_m;

  const std::vector<double> grid = makeUniformGrid(1801);
  for (int level = 0; level <= kMaxLevel; ++level) {
    MotorLevel row;
    row.level = level;
    row.nut_travel_m = level == 0 ? free_nut : levelNut(s, level);
    row.spindle_angle_rad = calcSpindleAngle(row.nut_travel_m);
    row.motor_angle_rad = calcMotorAngle(row.nut_travel_m);
    row.encoder_counts = calcEncoderCounts(row.nut_travel_m);
    p[kLevel] = level;
    const Curve c = mech.calcCurve(p, grid);
    if (!c.valid())
      throw InputError("params", "level " + std::to_string(level) + " is invalid: " + c.invalid_reason);
    if (level > 0) {
      const CurvePeak pk = findCurvePeak(c);
      row.peak_torque_Nm = pk.torque_Nm;
      row.pata_rad = pk.angle_rad;
    }
    t.levels.push_back(row);
  }
  return t;
}

}  // namespace exo::torque
