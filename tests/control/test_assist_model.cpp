// The default mechanism (SPEC 4.3 equations) and the generic inverses on the interface.
#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/control/simple_assist_model.hpp"

using namespace exo;
using namespace exo::control;

TEST(SimpleAssist, RodAndTangentFollowSeed002Equations) {
  const SimpleAssistModel m;
  // beta = -30 deg: pulley at its start, d = 0, l_p = 0 (eq. 1, 3, 4).
  EXPECT_NEAR(m.calcTangentChange(degToRad(-30.0)), 0.0, 1e-12);
  EXPECT_NEAR(m.calcRodNutTravel(degToRad(-30.0)), 0.0, 1e-12);
  // beta = +30 deg: d = 2 r_2 tan 30 = 46.188 mm; d_c = d + 14 mm; x_n = -d / tan 45 deg.
  const double d = 2.0 * 0.040 * std::tan(degToRad(30.0));
  EXPECT_NEAR(m.calcRodNutTravel(degToRad(30.0)), -d, 1e-12);
  EXPECT_NEAR(m.calcTangentChange(degToRad(30.0)), std::sqrt(std::pow(d + 0.014, 2) - 0.014 * 0.014), 1e-12);
  // Eq. 9: F_s = K (x_n + l_0 + l_p).
  const double lp = m.calcTangentChange(0.0);
  EXPECT_NEAR(m.calcSpringForce({0.002, 0.0, 1.0}), 12000.0 * (0.002 + 0.005 + lp), 1e-9);
}

TEST(SimpleAssist, PataMovesFrom150To90DegOverTheRail) {
  const SimpleAssistModel m;  // SPEC 4.2: beta -30 -> +30 deg moves the PATA 150 -> 90 deg
  EXPECT_NEAR(radToDeg(m.calcPata(degToRad(-30.0))), 150.0, 1e-9);
  EXPECT_NEAR(radToDeg(m.calcPata(degToRad(30.0))), 90.0, 1e-9);
  EXPECT_NEAR(radToDeg(m.calcBetaForPata(degToRad(110.0))), 10.0, 1e-9);
  EXPECT_NEAR(radToDeg(m.calcBetaForPata(degToRad(20.0))), 30.0, 1e-9);  // clamped to the rail
  EXPECT_NEAR(radToDeg(m.calcBetaForPata(degToRad(175.0))), -30.0, 1e-9);
}

TEST(SimpleAssist, TorquePeaksAtThePataAndVanishesWhenSlackOrFarAway) {
  const SimpleAssistModel m;
  const double beta = degToRad(10.0), pata = m.calcPata(beta), x = -0.02;
  const double peak = m.calcAssistTorque({x, beta, pata});
  EXPECT_NEAR(peak, m.calcSpringForce({x, beta, pata}) * 0.020, 1e-12);  // tau = F_s r at the PATA
  for (double deg = 0.0; deg <= 180.0; deg += 0.5) {
    const double th = degToRad(deg);
    EXPECT_LE(m.calcAssistTorque({x, beta, th}), peak + 1e-12);
    if (std::abs(th - pata) >= kPi / 2) {
      EXPECT_EQ(m.calcAssistTorque({x, beta, th}), 0.0);
    }
    // A slack wire (travel below the taut point) gives no force and no torque at any angle.
    const double slack = -(0.005 + m.calcTangentChange(beta)) - 1e-4;
    EXPECT_EQ(m.calcSpringForce({slack, beta, th}), 0.0);
    EXPECT_EQ(m.calcAssistTorque({slack, beta, th}), 0.0);
  }
}

TEST(SimpleAssist, SpringEnergyDerivativeIsTheForce) {
  const SimpleAssistModel m;
  const double beta = degToRad(-5.0);
  for (double x = -0.03; x <= 0.02; x += 0.0025) {
    const double h = 1e-7;  // central difference of a quadratic: exact up to round-off
    const double fd = (m.calcSpringEnergy({x + h, beta, 0}) - m.calcSpringEnergy({x - h, beta, 0})) / (2 * h);
    EXPECT_NEAR(fd, m.calcSpringForce({x, beta, 0}), 1e-4) << x;
  }
}

TEST(SimpleAssist, GenericInversesFindTautPointAndLevelTravel) {
  const SimpleAssistModel m;
  const double beta = degToRad(10.0);
  const double taut = findSlackLimit(m, beta, -0.08, 0.05);
  EXPECT_NEAR(taut, -(0.005 + m.calcTangentChange(beta)), 1e-9);
  const double x = findTravelForPeakTorque(m, beta, 5.0, taut, 0.05);
  EXPECT_NEAR(m.calcAssistTorque({x, beta, m.calcPata(beta)}), 5.0, 1e-6);
  // tau = K (x + l0 + lp) r  =>  x = tau / (r K) - l0 - lp (seed 002 eq. 10 in travel form).
  EXPECT_NEAR(x, 5.0 / (0.020 * 12000.0) - 0.005 - m.calcTangentChange(beta), 1e-9);
  EXPECT_THROW(findTravelForPeakTorque(m, beta, 500.0, taut, 0.05), InputError);
  EXPECT_THROW(findSlackLimit(m, beta, 0.0, 0.05), InputError);  // already taut at the low end
}

TEST(SimpleAssist, BadParametersNameTheField) {
  SimpleAssistParams p;
  p.force_arm_m = 0.0;
  try {
    SimpleAssistModel m(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "force_arm_m");
  }
  EXPECT_TRUE(setSimpleAssistParam(p, "force_arm_m", 0.03));
  EXPECT_FALSE(setSimpleAssistParam(p, "nonsense", 1.0));
  EXPECT_THROW(setSimpleAssistParam(p, "stiffness_N_per_m", std::nan("")), InputError);
  EXPECT_EQ(simpleAssistParams().size(), 8u);
}
