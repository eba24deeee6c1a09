// The HIT-POSE pulley/wire generator against every fact SPEC 4.2 states (PATA range and
// monotonicity, critical-angle trends), energy consistency, and invalid sets.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "exo/common/units.hpp"
#include "exo/torque/motorised.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/pulley_beta.hpp"

using namespace exo;
using namespace exo::torque;
namespace pp = exo::torque::pulley_param;

namespace {

const std::vector<double>& grid1801() {
  static const std::vector<double> g = makeUniformGrid(1801);
  return g;
}

ParamValues withParam(ParamValues p, std::size_t i, double v) {
  p[i] = v;
  return p;
}

double pataDeg(const ParamValues& p) {
  return radToDeg(calcPata(PulleyMechanism(), p));
}

}  // namespace

TEST(Pulley, MetadataIsCompleteForEveryParameter) {
  const PulleyMechanism m;
  std::set<std::string> keys;
  ASSERT_EQ(m.params().size(), static_cast<std::size_t>(pp::kCount));
  for (const auto& meta : m.params()) {
    EXPECT_TRUE(keys.insert(meta.key).second) << meta.key;
    EXPECT_FALSE(meta.label.empty()) << meta.key;
    EXPECT_FALSE(meta.symbol.empty()) << meta.key;
    EXPECT_FALSE(meta.unit.si.empty()) << meta.key;
    EXPECT_FALSE(meta.description.empty()) << meta.key;
    EXPECT_LT(meta.min_value, meta.max_value) << meta.key;
    EXPECT_GE(meta.default_value, meta.min_value) << meta.key;
    EXPECT_LE(meta.default_value, meta.max_value) << meta.key;
    EXPECT_GT(meta.step, 0.0) << meta.key;
  }
  EXPECT_EQ(m.findParamsProblem(m.defaults()), "");
  EXPECT_EQ(m.indexOf("beta"), pp::kBeta);
}

TEST(Pulley, DefaultsAreSeed001TableIII) {
  const ParamValues p = PulleyMechanism().defaults();
  EXPECT_DOUBLE_EQ(p[pp::kK], 12000.0);  // 12 N/mm
  EXPECT_DOUBLE_EQ(p[pp::kLi], 0.030);
  EXPECT_DOUBLE_EQ(p[pp::kR1], 0.020);
  EXPECT_DOUBLE_EQ(p[pp::kR2], 0.040);
  EXPECT_DOUBLE_EQ(p[pp::kR3], 0.003);
  EXPECT_DOUBLE_EQ(p[pp::kAlpha], degToRad(40.0));
  EXPECT_DOUBLE_EQ(p[pp::kRadius], 0.007);
  EXPECT_DOUBLE_EQ(p[pp::kBeta], 0.0);
}

// SPEC 4.2: "beta from -30 to +30 deg moves the PATA from about 150 to about 90 deg". "About":
// 3 deg, the accuracy to which the paper's eq. 4 (k "around 1") and its Fig. 8 can be read.
TEST(Pulley, PataIsAbout150DegAtBetaMinus30) {
  const ParamValues p = withParam(PulleyMechanism().defaults(), pp::kBeta, degToRad(-30.0));
  EXPECT_NEAR(pataDeg(p), 150.0, 3.0);
}

TEST(Pulley, PataIsAbout90DegAtBetaPlus30) {
  const ParamValues p = withParam(PulleyMechanism().defaults(), pp::kBeta, degToRad(30.0));
  EXPECT_NEAR(pataDeg(p), 90.0, 3.0);
}

TEST(Pulley, PataFallsMonotonicallyAsBetaRises) {
  const ParamValues base = PulleyMechanism().defaults();
  double prev = 1e9;
  for (double b = -30.0; b <= 30.0 + 1e-9; b += 1.0) {
    const double pata = pataDeg(withParam(base, pp::kBeta, degToRad(b)));
    EXPECT_LT(pata, prev - 0.5) << "beta " << b;  // at least 0.5 deg per degree of beta
    prev = pata;
  }
}

TEST(Pulley, PataFollowsEq4WithKNearOne) {
  // theta_PATA = theta_0 + alpha - k beta (seed 001 eq. 4), k "around 1": slopes within 20 %.
  const ParamValues base = PulleyMechanism().defaults();
  const double da = (pataDeg(withParam(base, pp::kAlpha, degToRad(45.0))) -
                     pataDeg(withParam(base, pp::kAlpha, degToRad(35.0)))) /
                    10.0;
  const double db = (pataDeg(withParam(base, pp::kBeta, degToRad(5.0))) -
                     pataDeg(withParam(base, pp::kBeta, degToRad(-5.0)))) /
                    10.0;
  EXPECT_NEAR(da, 1.0, 0.2);
  EXPECT_NEAR(db, -1.0, 0.2);
}

TEST(Pulley, CriticalAngleRisesWithAlpha) {
  const PulleyMechanism m;
  double prev = -1.0;
  for (double a = 20.0; a <= 60.0; a += 5.0) {
    const auto thc = m.calcCriticalAngle(withParam(m.defaults(), pp::kAlpha, degToRad(a)));
    ASSERT_TRUE(thc.has_value()) << a;
    EXPECT_GT(*thc, prev) << "alpha " << a;
    prev = *thc;
  }
}

TEST(Pulley, CriticalAngleFallsWithBeta) {
  const PulleyMechanism m;
  double prev = 1e9;
  for (double b = -30.0; b <= 30.0; b += 5.0) {
    const auto thc = m.calcCriticalAngle(withParam(m.defaults(), pp::kBeta, degToRad(b)));
    ASSERT_TRUE(thc.has_value()) << b;
    EXPECT_LT(*thc, prev) << "beta " << b;
    prev = *thc;
  }
}

TEST(Pulley, PhaseOneTorqueIsLowAndPhaseTwoRisesToThePeak) {
  const PulleyMechanism m;
  const ParamValues p = m.defaults();
  const Curve c = m.calcCurve(p, grid1801());
  ASSERT_TRUE(c.valid()) << c.invalid_reason;
  const double thc = *m.calcCriticalAngle(p);
  const CurvePeak pk = findCurvePeak(c);
  EXPECT_GT(pk.angle_rad, thc);
  for (std::size_t i = 0; i < c.theta_rad.size(); ++i) {
    if (c.theta_rad[i] < thc) {
      EXPECT_LT(c.torque_Nm[i], 0.4 * pk.torque_Nm) << i;
    }
    if (c.theta_rad[i] > thc && c.theta_rad[i] < pk.angle_rad - 1e-3) {
      EXPECT_GT(c.torque_Nm[i + 1], c.torque_Nm[i]) << i;  // rises through phase II
    }
  }
}

TEST(Pulley, SteppedCurveEqualsPointByPointEvaluation) {
  // calcRopeCurve takes sin/cos from the grid's step table and carries the rope direction along
  // uniform grids (issue 11, D-BENCH-2/3); every sample must equal an independent evaluation at
  // that angle alone (sincos and atan2 of its own) to 1e-12 of the peak: rounding drift only.
  const PulleyMechanism m;
  const MotorisedMechanism motorised;
  const std::vector<const Mechanism*> mechs{&m, &motorised};
  for (double beta : {-30.0, 0.0, 30.0}) {
    for (const Mechanism* mech : mechs) {
      const ParamValues p = withParam(mech->defaults(), pp::kBeta, degToRad(beta));
      for (const auto& grid : {grid1801(), makeUniformGrid(181)}) {
        const Curve c = mech->calcCurve(p, grid);
        ASSERT_TRUE(c.valid()) << c.invalid_reason;
        const double peak = findCurvePeak(c).torque_Nm;
        for (std::size_t i = 0; i < c.theta_rad.size(); ++i) {
          const Curve one = mech->calcCurve(p, {c.theta_rad[i]});
          EXPECT_NEAR(c.torque_Nm[i], one.torque_Nm[0], 1e-12 * peak) << mech->id() << " " << i;
          EXPECT_NEAR(c.energy_J[i], one.energy_J[0], 1e-12 * std::max(1.0, one.energy_J[0]))
              << mech->id() << " " << i;
        }
      }
    }
  }
}

TEST(Pulley, CurveSpansEqualTheFullRopeState) {
  // RopeSolver::spans (the curve's path) and at() (drawings, tests) are one construction: the
  // same length, arm and phase at every angle, the direction carried or not (D-BENCH-2).
  const PulleyGeometry g = pulleyGeometryOf(PulleyMechanism().defaults());
  const RopeSolver solver(g);
  const std::vector<double> grid = grid1801();
  std::vector<double> c, s;
  for (double t : grid) {
    c.push_back(std::cos(calcPulley2Angle(g, t)));
    s.push_back(std::sin(calcPulley2Angle(g, t)));
  }
  std::vector<RopeSpan> plain(grid.size()), carried(grid.size());
  solver.spans(grid.data(), c.data(), s.data(), grid.size(), nullptr, plain.data());
  RopeDirection dir;
  solver.spans(grid.data(), c.data(), s.data(), grid.size(), &dir, carried.data());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const RopeState st = solver.at(grid[i]);
    ASSERT_TRUE(st.valid() && plain[i].valid() && carried[i].valid()) << i;
    EXPECT_EQ(plain[i].length_m, st.length_m) << i;
    EXPECT_EQ(plain[i].moment_arm_m, st.moment_arm_m) << i;
    EXPECT_EQ(plain[i].on_bar, st.on_bar) << i;
    EXPECT_NEAR(carried[i].length_m, st.length_m, 1e-14) << i;  // no atan2 after phase I
    EXPECT_EQ(carried[i].moment_arm_m, st.moment_arm_m) << i;
  }
}

TEST(Pulley, ExtensionAtTheSafetyLimitIsThePretension) {
  // dL(170 deg) = L_i (seed 001 eq. 3): tau(170) = K L_i L_exo(170).
  const PulleyMechanism m;
  const ParamValues p = m.defaults();
  const Curve c = m.calcCurve(p, {kPulleyThetaMax});
  const RopeState st = calcRopeState(pulleyGeometryOf(p), kPulleyThetaMax);
  EXPECT_NEAR(c.torque_Nm[0], p[pp::kK] * p[pp::kLi] * st.moment_arm_m, 1e-12);
  EXPECT_NEAR(c.energy_J[0], 0.5 * p[pp::kK] * p[pp::kLi] * p[pp::kLi], 1e-12);
}

namespace {

/// Parameter sets for the energy checks: defaults, the beta and alpha extremes, and 20 random
/// valid sets (fixed seed).
std::vector<ParamValues> energySets() {
  const PulleyMechanism m;
  std::vector<ParamValues> sets{m.defaults()};
  for (double b : {-30.0, 30.0}) sets.push_back(withParam(m.defaults(), pp::kBeta, degToRad(b)));
  for (double a : {20.0, 60.0}) sets.push_back(withParam(m.defaults(), pp::kAlpha, degToRad(a)));
  std::mt19937 rng(20250101);
  while (sets.size() < 25) {
    ParamValues p = m.defaults();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto& meta = m.params()[i];
      std::uniform_real_distribution<double> u(meta.min_value, meta.max_value);
      p[i] = u(rng);
    }
    p[pp::kTravel] = 0.3;
    if (m.findParamsProblem(p).empty()) sets.push_back(p);
  }
  return sets;
}

}  // namespace

TEST(Pulley, EnergyEqualsTheIntegralOfTorqueWithinOnePercent) {
  // E(theta) - E(pi) = integral from theta to pi of tau (tau = -dE/dtheta). Trapezoid rule on
  // 0.1 deg; SPEC asks 1 %, of the largest energy change on the curve.
  const PulleyMechanism m;
  for (const ParamValues& p : energySets()) {
    const Curve c = m.calcCurve(p, grid1801());
    ASSERT_TRUE(c.valid()) << c.invalid_reason;
    const std::size_t n = c.theta_rad.size();
    double integral = 0.0, worst = 0.0, scale = 0.0;
    for (std::size_t k = n - 1; k-- > 0;) {
      integral +=
          0.5 * (c.torque_Nm[k] + c.torque_Nm[k + 1]) * (c.theta_rad[k + 1] - c.theta_rad[k]);
      const double de = c.energy_J[k] - c.energy_J[n - 1];
      worst = std::max(worst, std::abs(integral - de));
      scale = std::max(scale, std::abs(de));
    }
    EXPECT_LT(worst, 0.01 * scale);
    EXPECT_LT(worst, 1e-4 * scale);  // in fact far better: the model is exact by virtual work
  }
}

TEST(Pulley, TorqueIsMinusTheEnergyDerivative) {
  // Central differences, h = 1e-6 rad: truncation ~h^2 E''' and rounding ~1e-16 E / h; 1e-6 of
  // the peak torque bounds both. Points within 1e-5 rad of theta_c are skipped (E'' jumps there).
  const PulleyMechanism m;
  for (const ParamValues& p : energySets()) {
    const double thc = m.calcCriticalAngle(p).value_or(-1.0);
    const double h = 1e-6;
    const Curve c = m.calcCurve(p, grid1801());
    const double peak = findCurvePeak(c).torque_Nm;
    for (double d = 1.0; d < 180.0; d += 3.0) {
      const double t = degToRad(d);
      if (std::abs(t - thc) < 1e-5) continue;
      const Curve fd = m.calcCurve(p, {t - h, t, t + h});
      ASSERT_TRUE(fd.valid());
      const double dE = (fd.energy_J[2] - fd.energy_J[0]) / (2 * h);
      EXPECT_NEAR(fd.torque_Nm[1], -dE, 1e-6 * std::max(1.0, peak)) << d;
    }
  }
}

TEST(Pulley, SpringPastItsTravelIsInvalidWithTheAngle) {
  const PulleyMechanism m;
  const ParamValues p = withParam(m.defaults(), pp::kTravel, 0.040);
  const Curve c = m.calcCurve(p, grid1801());
  EXPECT_FALSE(c.valid());
  EXPECT_NE(c.invalid_reason.find("pass its travel"), std::string::npos) << c.invalid_reason;
  EXPECT_NE(c.invalid_reason.find("theta = 0 deg"), std::string::npos) << c.invalid_reason;
  EXPECT_TRUE(c.torque_Nm.empty());
  EXPECT_TRUE(c.energy_J.empty());
  EXPECT_EQ(m.findParamsProblem(p), c.invalid_reason);
}

TEST(Pulley, OverlappingPulleyAndBarIsInvalid) {
  const PulleyMechanism m;
  ParamValues p = m.defaults();
  p[pp::kR1] = 0.012;
  p[pp::kR3] = 0.006;  // R + r3 = 13 mm > r1
  const std::string why = m.findParamsProblem(p);
  EXPECT_NE(why.find("overlaps the joint bar"), std::string::npos) << why;
}

TEST(Pulley, OutOfRangeValueNamesTheKeyAndTheRange) {
  const PulleyMechanism m;
  const std::string why = m.findParamsProblem(withParam(m.defaults(), pp::kBeta, degToRad(40.0)));
  EXPECT_NE(why.find("beta"), std::string::npos) << why;
  EXPECT_NE(why.find("-30"), std::string::npos) << why;
  const std::string nan_why = m.findParamsProblem(withParam(m.defaults(), pp::kR1, std::nan("")));
  EXPECT_NE(nan_why.find("r1"), std::string::npos) << nan_why;
  EXPECT_NE(m.findParamsProblem(ParamValues{1.0}), "");
}

TEST(Pulley, RandomSetsGiveFiniteCurvesOrAReasonNeverNaN) {
  // 400 sets drawn uniformly inside the metadata ranges (fixed seed): each is valid with finite
  // numbers, or invalid with a reason and no samples.
  const PulleyMechanism m;
  std::mt19937 rng(4242);
  int valid = 0;
  for (int k = 0; k < 400; ++k) {
    ParamValues p = m.defaults();
    for (std::size_t i = 0; i < p.size(); ++i) {
      std::uniform_real_distribution<double> u(m.params()[i].min_value, m.params()[i].max_value);
      p[i] = u(rng);
    }
    const Curve c = m.calcCurve(p, makeUniformGrid(181));
    if (c.valid()) {
      ++valid;
      for (std::size_t i = 0; i < c.torque_Nm.size(); ++i) {
        ASSERT_TRUE(std::isfinite(c.torque_Nm[i]) && std::isfinite(c.energy_J[i]));
      }
    } else {
      EXPECT_FALSE(c.invalid_reason.empty());
      EXPECT_TRUE(c.torque_Nm.empty());
    }
  }
  EXPECT_GT(valid, 40);  // the ranges are mostly usable
}

TEST(Pulley, OverCentreNearTheTopForLargeBeta) {
  // D-TORQUE-B-4: with beta = +30 deg the rope passes over the joint's centre below 170 deg,
  // and the torque turns negative there; with beta = 0 it stays positive up to 170 deg.
  const PulleyMechanism m;
  const Curve c30 =
      m.calcCurve(withParam(m.defaults(), pp::kBeta, degToRad(30.0)), {degToRad(170.0)});
  EXPECT_LT(c30.torque_Nm[0], 0.0);
  const Curve c0 = m.calcCurve(m.defaults(), makeUniformGrid(171 * 10));
  for (std::size_t i = 0; i < c0.theta_rad.size(); ++i)
    if (c0.theta_rad[i] <= kPulleyThetaMax) {
      EXPECT_GT(c0.torque_Nm[i], 0.0) << i;
    }
}
