// Mode machine: PATA capture rule, ratchet and reset, level and free-mode travels.
#include <gtest/gtest.h>

#include <cmath>

#include "exo/common/check.hpp"
#include "exo/common/units.hpp"
#include "exo/control/mode_machine.hpp"
#include "exo/control/simple_assist_model.hpp"

using namespace exo;
using namespace exo::control;

namespace {
const SimpleAssistModel kModel;
constexpr double kTau = 5.15;  // N m, about tau_d of a 1.75 m, 70 kg wearer

// Feeds the arm at 100 Hz over [t0, t1) with angle f(t) (deg).
template <class F>
void feedArm(ModeMachine& m, double t0, double t1, F f) {
  for (int i = static_cast<int>(std::lround(t0 * 100)); i < std::lround(t1 * 100); ++i)
    m.armSample(i / 100.0, degToRad(f(i / 100.0)));
}
}  // namespace

TEST(ModeMachine, StartsInFreeModeWithASlackWire) {
  ModeMachine m(kModel, {}, kTau);
  EXPECT_EQ(m.mode(), 0);
  EXPECT_FALSE(m.ratchetLatched());
  EXPECT_NEAR(radToDeg(m.beta()), -30.0, 1e-12);
  EXPECT_NEAR(m.nutTarget(), m.levels().taut_m - 1e-3, 1e-12);
  for (double deg = 0; deg <= 180; deg += 5)
    EXPECT_EQ(kModel.calcAssistTorque({m.nutTarget(), m.beta(), degToRad(deg)}), 0.0);
}

TEST(ModeMachine, LevelsAreTauDThenSixMillimetreSteps) {
  ModeMachine m(kModel, {}, kTau);
  m.command(1, 0.0);
  const double x1 = m.nutTarget();
  EXPECT_NEAR(kModel.calcAssistTorque({x1, m.beta(), m.pata()}), kTau, 1e-6);
  m.command(2, 1.0);
  EXPECT_NEAR(m.nutTarget() - x1, 6e-3, 1e-12);
  m.command(3, 2.0);
  EXPECT_NEAR(m.nutTarget() - x1, 12e-3, 1e-12);
  // Each 6 mm adds K * 6 mm * r = 12000 * 0.006 * 0.02 = 1.44 N m at the PATA.
  EXPECT_NEAR(m.levels().torque_Nm[2] - m.levels().torque_Nm[1], 1.44, 1e-9);
  m.command(0, 3.0);
  EXPECT_EQ(kModel.calcSpringForce({m.nutTarget(), m.beta(), 0.0}), 0.0);
}

TEST(ModeMachine, CaptureIgnoresWindowsWithTenDegreesOrMoreAndTakesTheFirstValidOne) {
  ModeMachine m(kModel, {}, kTau);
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
  EXPECT_NEAR(radToDeg(m.pata()), radToDeg(m.capture()->mean_rad), 1e-9);
}

TEST(ModeMachine, CaptureWindowsStartAtTheFirstSampleInModeMinusOne) {
  ModeMachine m(kModel, {}, kTau);
  feedArm(m, 0.0, 5.0, [](double) { return 30.0; });  // held, but not in mode -1: ignored
  EXPECT_FALSE(m.capture());
  m.command(-1, 5.3);
  feedArm(m, 5.3, 7.0, [](double) { return 120.0; });
  ASSERT_TRUE(m.capture());
  EXPECT_NEAR(m.capture()->start_s, 5.3, 1e-12);
  EXPECT_NEAR(*m.capturedAt(), 6.3, 1e-9);
}

TEST(ModeMachine, RatchetIsResetByMinusOneAfterATask) {
  ModeMachine m(kModel, {}, kTau);
  m.command(-1, 0.0);
  feedArm(m, 0.0, 1.01, [](double) { return 100.0; });
  m.nutArrived(30.0);
  ASSERT_TRUE(m.ratchetLatched());
  m.command(1, 31.0);
  m.nutArrived(40.0);  // arriving at a level changes nothing
  EXPECT_TRUE(m.ratchetLatched());
  m.command(-1, 50.0);  // task done: reset
  EXPECT_NEAR(m.nutTarget(), m.levels().free_m, 1e-12);  // the wire is slackened first
  feedArm(m, 50.0, 53.0, [](double) { return 60.0; });   // no capture during a reset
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
  ModeMachine m(kModel, {}, kTau);
  m.command(-1, 0.0);
  feedArm(m, 0.0, 1.01, [](double) { return 20.0; });  // arm hanging: PATA 20 deg is not settable
  ASSERT_TRUE(m.capture());
  m.nutArrived(70.0);
  EXPECT_NEAR(radToDeg(m.beta()), 30.0, 1e-12);
  ASSERT_FALSE(m.warnings().empty());
  EXPECT_NE(m.warnings().back().find("outside the settable range"), std::string::npos);
}

TEST(ModeMachine, ACommandDuringTheRodPushLeavesTheRod) {
  ModeMachine m(kModel, {}, kTau);
  m.command(-1, 0.0);
  feedArm(m, 0.0, 1.01, [](double) { return 100.0; });
  m.command(1, 5.0);
  m.nutArrived(20.0);
  EXPECT_FALSE(m.ratchetLatched());
  EXPECT_NEAR(radToDeg(m.beta()), -30.0, 1e-12);
  EXPECT_NE(m.warnings().back().find("rod was being pushed"), std::string::npos);
}

TEST(ModeMachine, BadModesAndTorquesAreRejected) {
  ModeMachine m(kModel, {}, kTau);
  EXPECT_THROW(m.command(4, 0.0), InputError);
  EXPECT_THROW(m.command(-2, 0.0), InputError);
  EXPECT_THROW(ModeMachine(kModel, {}, 0.0), InputError);
  EXPECT_THROW(ModeMachine(kModel, {}, 200.0), InputError);  // beyond the stroke
  ModeParams p;
  EXPECT_TRUE(setModeParam(p, "level_step_m", 3e-3));
  EXPECT_THROW(setModeParam(p, "window_s", 0.0), InputError);
}
