// The controller's mechanism is core/torque's motorised model: same curves, same level table,
// same free-mode rule, same inverse for beta; plus its own invariants (virtual work).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/torque/pulley.hpp"
#include "exo/torque/pulley_beta.hpp"
#include "test_models.hpp"

using namespace exo;
using namespace exo::control;

namespace {
const MotorisedAssistModel& kModel = fakes::motorised();
const double kBetas[] = {degToRad(-30.0), degToRad(-7.5), degToRad(10.0), degToRad(30.0)};
}  // namespace

TEST(MotorisedAssist, AtEachLevelTheTorqueIsTheTorqueModelsCurve) {
  const torque::MotorisedMechanism mech;
  const std::vector<double> grid = torque::makeUniformGrid(361);
  for (double beta : kBetas) {
    const torque::MotorisedLevels t = kModel.levelTable(beta);
    for (int level = 1; level <= 3; ++level) {
      const torque::Curve c = mech.calcCurve(kModel.paramsAt(beta, level), grid);
      ASSERT_TRUE(c.valid()) << c.invalid_reason;
      const double x = t.levels[static_cast<std::size_t>(level)].nut_travel_m;
      for (std::size_t i = 0; i < grid.size(); ++i) {
        // Same arithmetic; the curve steps cos/sin of the pulley angle by rotation (drift
        // ~3e-14 rad), so 1e-9 N m and 1e-9 J are round-off bounds with a wide margin.
        const AssistState s{x, beta, grid[i]};
        EXPECT_NEAR(kModel.calcAssistTorque(s), c.torque_Nm[i], 1e-9) << level << " " << grid[i];
        EXPECT_NEAR(kModel.calcSpringEnergy(s), c.energy_J[i], 1e-9);
      }
    }
  }
}

TEST(MotorisedAssist, ModeTravelsAreTheTorqueLevelTable) {
  const Wearer& w = fakes::testWearer();
  EXPECT_EQ(kModel.targetTorque(), calcAssistTarget(w));
  for (double beta : kBetas) {
    const torque::MotorisedLevels t = kModel.levelTable(beta);
    const ModeTravels m = kModel.calcModeTravels(beta);
    EXPECT_EQ(m.slack_limit_m, t.levels[0].nut_travel_m);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(m.level_m[i], t.levels[i + 1].nut_travel_m);
      EXPECT_EQ(m.peak_torque_Nm[i], t.levels[i + 1].peak_torque_Nm);
    }
    EXPECT_NEAR(m.level_m[1] - m.level_m[0], 6e-3, 1e-15);
    EXPECT_EQ(m.pata_rad, t.levels[1].pata_rad);
    EXPECT_EQ(kModel.calcPata(beta), t.levels[1].pata_rad);
    EXPECT_EQ(kModel.calcRodNutTravel(beta), t.pata_nut_travel_m);  // seed 002 eq. 1-2
  }
}

TEST(MotorisedAssist, BelowTheSlackLimitForceAndTorqueAreExactlyZero) {
  for (double beta : kBetas) {
    const double slack = kModel.calcModeTravels(beta).slack_limit_m;
    // The limit is found on core/torque's 0.25 deg grid; between samples the rope can be
    // longer by ~L_exo x 0.125 deg ~ 60 um at most, so 0.1 mm below it must be slack everywhere.
    for (double deg = 0.0; deg <= 180.0; deg += 0.05) {
      const AssistState s{slack - 1e-4, beta, degToRad(deg)};
      ASSERT_EQ(kModel.calcSpringForce(s), 0.0) << deg;
      ASSERT_EQ(kModel.calcAssistTorque(s), 0.0) << deg;
    }
    // And the limit is tight: 0.1 mm above it the wire pulls at some angle.
    double most = 0.0;
    for (double deg = 0.0; deg <= 180.0; deg += 0.25)
      most = std::max(most, kModel.calcSpringForce({slack + 1e-4, beta, degToRad(deg)}));
    EXPECT_GT(most, 0.0);
  }
}

TEST(MotorisedAssist, VirtualWorkForceIsDEDxAndTorqueIsMinusDEDtheta) {
  const double beta = degToRad(10.0);
  const double x = kModel.calcModeTravels(beta).level_m[1];
  for (double deg = 20.0; deg <= 160.0; deg += 10.0) {
    const double th = degToRad(deg);
    // Central differences of a C1 function (the rope length is C1 through the bar phase
    // change): error ~h^2 E''' ~ 1e-10 with h = 1e-6; tolerance 1e-6 of the value.
    const double h = 1e-6;
    const double dEdx =
        (kModel.calcSpringEnergy({x + h, beta, th}) - kModel.calcSpringEnergy({x - h, beta, th})) /
        (2 * h);
    EXPECT_NEAR(dEdx, kModel.calcSpringForce({x, beta, th}),
                1e-6 * kModel.calcSpringForce({x, beta, th}) + 1e-9);
    const double dEdt =
        (kModel.calcSpringEnergy({x, beta, th + h}) - kModel.calcSpringEnergy({x, beta, th - h})) /
        (2 * h);
    const double tau = kModel.calcAssistTorque({x, beta, th});
    EXPECT_NEAR(-dEdt, tau, 1e-6 * std::abs(tau) + 1e-7) << deg;
  }
}

TEST(MotorisedAssist, BetaForPataIsTorqueSolveBetaClampedToTheRail) {
  const auto [lo, hi] = kModel.betaRange();
  EXPECT_NEAR(radToDeg(lo), -30.0, 1e-12);
  EXPECT_NEAR(radToDeg(hi), 30.0, 1e-12);
  const torque::MotorisedMechanism mech;
  for (double task : {100.0, 110.0, 120.0}) {
    const double beta = kModel.calcBetaForPata(degToRad(task));
    EXPECT_NEAR(beta,
                torque::solveBetaForPata(mech, kModel.paramsAt(0.0, 1), degToRad(task)).beta_rad,
                1e-15);
    EXPECT_NEAR(radToDeg(kModel.calcPata(beta)), task, 0.01);  // solveBetaForPata's guarantee
  }
  EXPECT_EQ(kModel.calcBetaForPata(degToRad(20.0)), hi);   // below the reach: rod fully in
  EXPECT_EQ(kModel.calcBetaForPata(degToRad(175.0)), lo);  // above it: rod at rest
  // PATA falls as beta rises.
  EXPECT_GT(kModel.calcPata(lo), kModel.calcPata(0.0));
  EXPECT_GT(kModel.calcPata(0.0), kModel.calcPata(hi));
}

TEST(MotorisedAssist, ConstantsComeFromTheParameterSet) {
  // Doubling K in the set doubles the force at the same travel and angle: nothing in
  // core/control holds its own K.
  torque::ParamValues p = kModel.paramsAt(kModel.betaRange().first, 1);
  p[torque::motorised_param::kK] *= 2.0;
  const MotorisedAssistModel stiff(p, fakes::testWearer());
  const double beta = degToRad(0.0), th = degToRad(100.0), x = 0.0;
  EXPECT_GT(kModel.calcSpringForce({x, beta, th}), 0.0);
  // The level table (and so theta_r and L_A'B'(theta_r)) depends on K too: compare at one
  // setting's own reference, the extension at the level-1 nut at theta_r is tau / (r K).
  const torque::MotorisedLevels a = kModel.levelTable(beta), b = stiff.levelTable(beta);
  EXPECT_NEAR(a.force_arm_m * (a.levels[1].nut_travel_m + 0.005 + a.inner_tangent_m) * 12000.0,
              kModel.targetTorque(), 1e-9);
  EXPECT_NEAR(b.force_arm_m * (b.levels[1].nut_travel_m + 0.005 + b.inner_tangent_m) * 24000.0,
              stiff.targetTorque(), 1e-9);
  p[torque::motorised_param::kR2] = 0.001;  // below the rail's range
  EXPECT_THROW(MotorisedAssistModel(p, fakes::testWearer()), InputError);
  EXPECT_THROW(MotorisedAssistModel({1.0, 2.0}, fakes::testWearer()), InputError);
  EXPECT_THROW(makeDefaultAssistModel(fakes::testWearer(), {}), InputError);  // no preset found
}

TEST(MotorisedAssist, OneNutAxisLevelsClearTheRodButFreeModeNeedsLostMotion) {
  // D-CONTROL-15 against core/torque's level table, over the whole rail.
  const auto [lo, hi] = kModel.betaRange();
  const double deepest = kModel.calcRodNutTravel(hi);  // the rail's end: -46.19 mm at delta 45 deg
  for (double deg = -30.0; deg <= 30.0; deg += 2.5) {
    const double beta = degToRad(deg);
    const double rod = kModel.calcRodNutTravel(beta);
    const ModeTravels m = kModel.calcModeTravels(beta);
    // Every level lies above (on the pull side of) the rod-push position, by 17.3 mm (beta
    // +30 deg) to 29.6 mm (-30 deg): a level stroke never reaches the latched rod.
    EXPECT_GT(m.level_m[0] - rod, 17e-3) << deg;
    // The slack limit lies 18-28 mm below it, and for beta >= -5 deg (PATA <= 125 deg) below
    // the rail's end: on one literal axis the nut could not slacken the wire without pushing
    // the rod (further than the rail allows).
    EXPECT_LT(m.slack_limit_m - rod, -18e-3) << deg;
    if (deg >= -5.0) {
      EXPECT_LT(m.slack_limit_m, deepest) << deg;
    }
  }
  (void)lo;
}
