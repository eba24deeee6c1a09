// The preview's policy shared by the studio and the CLI (preview_policy.hpp).

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "exo/control/preview_policy.hpp"
#include "exo/control/preview_setup.hpp"
#include "test_models.hpp"

using namespace exo;
using namespace exo::control;

namespace {
PreviewInputs levelsScript() {
  PreviewInputs in;
  in.wearer = fakes::testWearer();
  in.mechanism = &fakes::motorised();
  applyScript(makeScript("levels"), in);
  in.duration_s = 12.0;
  return in;
}
}  // namespace

TEST(PreviewPolicy, AStableLoopRunsAndIsComparedWithThePaper) {
  const PreviewOutcome o = runCheckedPreview(levelsScript());
  ASSERT_TRUE(o.result) << o.error;
  EXPECT_TRUE(o.error.empty()) << o.error;
  EXPECT_TRUE(o.stability.stable);
  EXPECT_EQ(o.paper.latency_s, levelsScript().modes.command_latency_s);
}

TEST(PreviewPolicy, AnUnstableLoopIsRefusedWithItsPolesAndNotSimulated) {
  PreviewInputs in = levelsScript();
  in.loop.kp_A_per_rad = 50.0;  // A/rad: |z| = 1.33 with the default drive (2.5 kHz loop)
  const PreviewOutcome o = runCheckedPreview(in);
  EXPECT_FALSE(o.result);
  EXPECT_FALSE(o.stability.stable);
  EXPECT_NE(o.error.find("unstable"), std::string::npos) << o.error;
  EXPECT_NE(o.error.find(o.stability.summary), std::string::npos) << o.error;
}

TEST(PreviewPolicy, BadTablesAreReportedByFieldNotThrown) {
  PreviewInputs in = levelsScript();
  in.drive.bus_voltage_V = -1.0;
  const PreviewOutcome o = runCheckedPreview(in);
  EXPECT_FALSE(o.result);
  EXPECT_NE(o.error.find("bus_voltage_V"), std::string::npos) << o.error;
}

TEST(PreviewPolicy, SeedTwoFiguresAreTheSpecsOnes) {
  // SPEC 4.3: 74 +- 37 ms response, 1.2 W per level transition, about 34 h; seed 002's measured
  // nut step 5.968 +- 0.262 mm for a 6 mm command.
  const Seed002Figures& f = seed002Figures();
  EXPECT_DOUBLE_EQ(f.response_s, 0.07372);
  EXPECT_DOUBLE_EQ(f.response_sd_s, 0.03668);
  EXPECT_DOUBLE_EQ(f.step_power_W, 1.2);
  EXPECT_DOUBLE_EQ(f.battery_life_h, 34.0);
  EXPECT_DOUBLE_EQ(f.step_m, 5.968e-3);
  EXPECT_DOUBLE_EQ(f.step_sd_m, 0.262e-3);
}

TEST(PreviewPolicy, TwoThreadsSharingOneModelGetTheSameRunAsOne) {
  // MotorisedAssistModel's per-beta cache (mutex) and its per-thread rope memo are the only
  // state shared between runs; the studio's worker and the GUI thread may use one model at once.
  // Under ThreadSanitizer (tools/bootstrap.sh test) a race here is reported; in every build the
  // two concurrent runs must give exactly the single-threaded series.
  const PreviewInputs in = levelsScript();
  const PreviewOutcome alone = runCheckedPreview(in);
  ASSERT_TRUE(alone.result) << alone.error;
  PreviewOutcome a, b;
  std::thread ta([&] { a = runCheckedPreview(in); });
  std::thread tb([&] { b = runCheckedPreview(in); });
  ta.join();
  tb.join();
  ASSERT_TRUE(a.result && b.result);
  EXPECT_EQ(a.result->series.nut_travel_m, alone.result->series.nut_travel_m);
  EXPECT_EQ(b.result->series.assist_torque_Nm, alone.result->series.assist_torque_Nm);
  EXPECT_EQ(a.result->energy.battery_J, b.result->energy.battery_J);
}

// Issue 11: the studio runs the preview on a LongTask; the run says how far it is and stops
// when asked, and a Cancel is not turned into the outcome's error (D-TASK-5).
TEST(PreviewPolicy, ProgressIsReportedAndCancelPassesThrough) {
  PreviewInputs in = levelsScript();  // 12 s at 2.5 kHz: 30 001 control periods
  std::atomic<double> fraction{0.0};
  std::atomic<bool> cancel{false};
  in.progress = Progress(&fraction, &cancel);
  const PreviewOutcome o = runCheckedPreview(in);
  ASSERT_TRUE(o.result) << o.error;
  EXPECT_DOUBLE_EQ(fraction.load(), 1.0);
  // The same run as without a Progress.
  PreviewInputs plain = levelsScript();
  EXPECT_EQ(runCheckedPreview(plain).result->series.nut_travel_m, o.result->series.nut_travel_m);
  cancel = true;
  EXPECT_THROW(runCheckedPreview(in), Cancelled);
  EXPECT_DOUBLE_EQ(fraction.load(), 0.0);  // stopped at the first check, before any period
}
