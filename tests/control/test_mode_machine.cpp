// Mode machine: PATA capture rule, ratchet and reset, level and free-mode travels.
#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/control/mode_machine.hpp"
#include "exo/torque/pulley.hpp"
#include "test_models.hpp"

using namespace exo;
using namespace exo::control;

namespace {
const MotorisedAssistModel& kModel = fakes::motorised();

// Feeds the arm at 100 Hz over [t0, t1) with angle f(t) (deg).
template <class F>
void feedArm(ModeMachine& m, double t0, double t1, F f) {
  for (int i = static_cast<int>(std::lround(t0 * 100)); i < std::lround(t1 * 100); ++i)
    m.armSample(i / 100.0, degToRad(f(i / 100.0)));
}
}  // namespace

TEST(ModeMachine, StartsInFreeModeWithASlackWire) {
  ModeMachine m(kModel, {});
  EXPECT_EQ(m.mode(), 0);
  EXPECT_FALSE(m.ratchetLatched());
  EXPECT_NEAR(radToDeg(m.beta()), -30.0, 1e-12);
  // The slack limit is core/torque's level-0 nut position; free mode parks 1 mm below it.
  EXPECT_EQ(m.levels().taut_m, kModel.levelTable(m.beta()).levels[0].nut_travel_m);
  EXPECT_NEAR(m.nutTarget(), m.levels().taut_m - 1e-3, 1e-12);
  for (double deg = 0; deg <= 180; deg += 0.25) {
    EXPECT_EQ(kModel.calcSpringForce({m.nutTarget(), m.beta(), degToRad(deg)}), 0.0);
    EXPECT_EQ(kModel.calcAssistTorque({m.nutTarget(), m.beta(), degToRad(deg)}), 0.0);
  }
}

TEST(ModeMachine, LevelsAreTheTorqueModelsLevelTable) {
  ModeMachine m(kModel, {});
  const torque::MotorisedLevels t = kModel.levelTable(m.beta());
  m.command(1, 0.0);
  const double x1 = m.nutTarget();
  EXPECT_EQ(x1, t.levels[1].nut_travel_m);  // the same numbers, not a re-derivation
  // Level 1 peaks at tau_d: eq. 9 fixes the force at theta_r, so the curve's maximum exceeds
  // tau_d by a fraction of a per cent (D-TORQUE-B-5): bound 1 %.
  const double tau_d = kModel.targetTorque();
  EXPECT_GE(m.levels().torque_Nm[0], tau_d - 1e-9);
  EXPECT_LT(m.levels().torque_Nm[0], 1.01 * tau_d);
  // The adapter's torque at the PATA equals the table's parabola-refined peak: the parabola's
  // error over +-0.1 deg is below 1e-4 N m for curvatures of a few N m per rad^2.
  EXPECT_NEAR(kModel.calcAssistTorque({x1, m.beta(), m.pata()}), m.levels().torque_Nm[0], 1e-4);
  m.command(2, 1.0);
  EXPECT_NEAR(m.nutTarget() - x1, 6e-3, 1e-12);
  m.command(3, 2.0);
  EXPECT_NEAR(m.nutTarget() - x1, 12e-3, 1e-12);
  EXPECT_GT(m.levels().torque_Nm[1], m.levels().torque_Nm[0]);
  EXPECT_GT(m.levels().torque_Nm[2], m.levels().torque_Nm[1]);
  m.command(0, 3.0);
  for (double deg = 0; deg <= 180; deg += 1)
    EXPECT_EQ(kModel.calcSpringForce({m.nutTarget(), m.beta(), degToRad(deg)}), 0.0);
}

TEST(ModeMachine, CaptureIgnoresWindowsWithTenDegreesOrMoreAndTakesTheFirstValidOne) {
  ModeMachine m(kModel, {});
  m.command(-1, 0.0);
  // Windows from the first sample (t = 0): [0,1) spread exactly 10 deg, [1,2) 12 deg: both
  // ignored; [2,3) 9.8 deg around 115 deg: captured; [3,4) a steadier hold at 100 deg is not
  // used (only the first valid value counts).
  feedArm(m, 0.0, 1.0, [](double t) { return std::fmod(t, 0.5) < 0.25 ? 100.0 : 110.0; });
  feedArm(m, 1.0, 2.0, [](double t) { return 100.0 + 12.0 * (t - 1.0); });
  EXPECT_FALSE(m.capture());
  feedArm(m, 2.0, 3.0, [](double t) { return 110.1 + 9.8 * (t - 2.0); });
  EXPECT_FALSE(m.capture());  // judged only when the window has ended
  feedArm(m, 3.0, 4.0, [](double) { return 100.0; });
  ASSERT_TRUE(m.capture());
  EXPECT_DOUBLE_EQ(m.capture()->start_s, 2.0);
  EXPECT_NEAR(radToDeg(m.capture()->mean_rad), 115.0, 0.1);  // mean of a ramp, joint-encoder counts
  EXPECT_NEAR(*m.capturedAt(), 3.0, 1e-12);
  // The nut now pushes the rod; the ratchet latches only when it arrives.
  const double beta = kModel.calcBetaForPata(m.capture()->mean_rad);
  EXPECT_NEAR(m.nutTarget(), kModel.calcRodNutTravel(beta), 1e-12);
  EXPECT_FALSE(m.ratchetLatched());
  m.nutArrived(60.0);
  EXPECT_TRUE(m.ratchetLatched());
  EXPECT_NEAR(m.beta(), beta, 1e-12);
  // core/torque's solveBetaForPata meets the PATA within 0.01 deg.
  EXPECT_NEAR(radToDeg(m.pata()), radToDeg(m.capture()->mean_rad), 0.01);
  EXPECT_EQ(m.pata(), kModel.levelTable(beta).levels[1].pata_rad);
}

TEST(ModeMachine, CaptureWindowsStartAtTheFirstSampleInModeMinusOne) {
  ModeMachine m(kModel, {});
  feedArm(m, 0.0, 5.0, [](double) { return 30.0; });  // held, but not in mode -1: ignored
  EXPECT_FALSE(m.capture());
  m.command(-1, 5.3);
  feedArm(m, 5.3, 7.0, [](double) { return 120.0; });
  ASSERT_TRUE(m.capture());
  EXPECT_NEAR(m.capture()->start_s, 5.3, 1e-12);
  EXPECT_NEAR(*m.capturedAt(), 6.3, 1e-9);
}

TEST(ModeMachine, RatchetIsResetByMinusOneAfterATask) {
  ModeMachine m(kModel, {});
  m.command(-1, 0.0);
  feedArm(m, 0.0, 1.01, [](double) { return 100.0; });
  m.nutArrived(30.0);
  ASSERT_TRUE(m.ratchetLatched());
  m.command(1, 31.0);
  m.nutArrived(40.0);  // arriving at a level changes nothing
  EXPECT_TRUE(m.ratchetLatched());
  m.command(-1, 50.0);                                       // task done: reset
  EXPECT_NEAR(m.nutTarget(), m.levels().free_m, 1e-12);      // the wire is slackened first
  feedArm(m, 50.0, 53.0, [](double) { return 60.0; });       // no capture during a reset
  EXPECT_NEAR(radToDeg(m.capture()->mean_rad), 100.0, 0.1);  // still the task's capture
  EXPECT_TRUE(m.ratchetLatched());
  m.nutArrived(80.0);
  EXPECT_FALSE(m.ratchetLatched());
  EXPECT_NEAR(radToDeg(m.beta()), -30.0, 1e-12);
  m.command(0, 90.0);
  m.command(-1, 100.0);  // ratchet free again: a new capture is armed
  feedArm(m, 100.0, 101.01, [](double) { return 130.0; });
  ASSERT_TRUE(m.capture());
  EXPECT_NEAR(radToDeg(m.capture()->mean_rad), 130.0, 0.1);
}

TEST(ModeMachine, OutOfRangePataIsClampedWithAWarning) {
  ModeMachine m(kModel, {});
  m.command(-1, 0.0);
  feedArm(m, 0.0, 1.01, [](double) { return 20.0; });  // arm hanging: PATA 20 deg is not settable
  ASSERT_TRUE(m.capture());
  m.nutArrived(70.0);
  EXPECT_NEAR(radToDeg(m.beta()), 30.0, 1e-12);
  ASSERT_FALSE(m.warnings().empty());
  EXPECT_NE(m.warnings().back().find("outside the settable range"), std::string::npos);
}

TEST(ModeMachine, ACommandDuringTheRodPushLeavesTheRod) {
  ModeMachine m(kModel, {});
  m.command(-1, 0.0);
  feedArm(m, 0.0, 1.01, [](double) { return 100.0; });
  m.command(1, 5.0);
  m.nutArrived(20.0);
  EXPECT_FALSE(m.ratchetLatched());
  EXPECT_NEAR(radToDeg(m.beta()), -30.0, 1e-12);
  EXPECT_NE(m.warnings().back().find("rod was being pushed"), std::string::npos);
}

TEST(ModeMachine, BadModesAndTorquesAreRejected) {
  ModeMachine m(kModel, {});
  EXPECT_THROW(m.command(4, 0.0), InputError);
  EXPECT_THROW(m.command(-2, 0.0), InputError);
  ModeParams none;
  none.nut_min_m = 0.0;
  none.nut_max_m = 0.0;
  EXPECT_THROW(ModeMachine(kModel, none), InputError);  // level 1 beyond the stroke
  ModeParams p;
  EXPECT_TRUE(setModeParam(p, "free_slack_m", 2e-3));
  EXPECT_FALSE(setModeParam(p, "level_step_m", 3e-3));  // the torque model's 6 mm
  EXPECT_THROW(setModeParam(p, "window_s", 0.0), InputError);
}
