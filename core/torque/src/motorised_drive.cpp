// The semi-active device's drive train and level table (motorised.hpp, second half): pulley
// travel, inner tangent, nut travel, spindle and motor angles, encoder counts (seed 002 eq. 1-10)
// and the table of levels 0-3 the device file stores. The physics is told at the top of
// motorised.cpp.

#include <algorithm>
#include <cmath>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/torque/for_wearer.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"
#include "motorised_setting.hpp"

namespace exo::torque {

using detail::calcSetting;
using detail::levelNut;
using detail::Setting;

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

double calcPataNutTravel(const ParamValues& params, double beta_rad) {
  using namespace motorised_param;
  return -calcPulleyTravel(params[kR2], beta_rad) / std::tan(params[kDelta]);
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

double calcMotorAngle(double nut_travel_m) {
  return kGearRatio * calcSpindleAngle(nut_travel_m);
}

std::int64_t calcEncoderCounts(double nut_travel_m) {
  // docs/decisions.md D-TORQUE-B-7: quadrature, 4 x 1024 counts per motor turn.
  const double turns = calcMotorAngle(nut_travel_m) / (2.0 * kPi);
  return std::llround(turns * kEncoderLinesPerTurn * kQuadrature);
}

MotorisedLevels calcLevelTable(const Wearer& wearer, double beta_rad, const ParamValues& base,
                               const AssistTarget& target) {
  using namespace motorised_param;
  const MotorisedMechanism mech;
  checkParam(mech.params()[kBeta], beta_rad);
  ParamValues p = base;
  if (p.size() != kCount)
    throw InputError("params", "the level table needs " + std::to_string(kCount) +
                                   " motorised parameter values, got " + std::to_string(p.size()));
  MotorisedLevels t;
  t.beta_rad = beta_rad;
  p[kBeta] = beta_rad;
  p = motorisedSetForWearer(wearer, p, target);  // the one tau_low rule (for_wearer.hpp)
  t.target_torque_Nm = p[kTauLow];
  p[kLevel] = 1.0;
  if (std::string why = mech.findParamsProblem(p); !why.empty())
    throw InputError("params", "motorised set is invalid: " + why);
  const Setting s = calcSetting(p);
  t.pulley_travel_m = calcPulleyTravel(p[kR2], beta_rad);
  t.pata_nut_travel_m = calcPataNutTravel(p, beta_rad);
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
      throw InputError("params",
                       "level " + std::to_string(level) + " is invalid: " + c.invalid_reason);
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
