// The temporary SPEC 4.3 level-table model and the drive conversions (D-CONFIG-9).

#include <gtest/gtest.h>

#include <cmath>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/config/level_table_spec43.hpp"

using namespace exo;
using namespace exo::config;

namespace {
Wearer wearer(double h, double m) {
  WearerSpec s;
  s.height_m = h;
  s.mass_kg = m;
  return makeWearer(s);
}
}  // namespace

TEST(Drive, SixSpindleTurnsAreSixTimes333MotorTurnsInCounts) {
  const Drive d;  // GP 22 S 333:1, 1 mm pitch, 1024 counts (SPEC 4.3)
  EXPECT_EQ(countsPerSpindleTurn(d), 333 * 1024);
  EXPECT_DOUBLE_EQ(spindleAngleFromNutTravel(d, 0.006), 6.0 * 2.0 * kPi);  // +6 mm = 6 turns
  EXPECT_EQ(motorCountsFromSpindleAngle(d, 6.0 * 2.0 * kPi), 6 * 333 * 1024);
  EXPECT_EQ(motorCountsFromSpindleAngle(d, -2.0 * kPi), -333 * 1024);
}

TEST(LevelTableSpec43, LowLevelIsHalfTheArmLoadAt90DegForTableIIIWearers) {
  // SPEC table III: tau_d = 0.5 tau_load(90 deg) within 2 %.
  const double rows[][3] = {{85, 1.75, 6.30}, {66, 1.88, 5.26}, {65, 1.65, 4.55}, {68, 1.70, 4.90}, {77, 1.75, 5.71}};
  for (const auto& r : rows) {
    const Wearer w = wearer(r[1], r[0]);
    const LevelTable t = calcLevelTableSpec43(Spec43Params{}, w, 0.0);
    ASSERT_EQ(t.levels.size(), 4u);
    EXPECT_DOUBLE_EQ(t.levels[1].peak_torque_Nm, calcTargetTorque(w));
    EXPECT_NEAR(t.levels[1].peak_torque_Nm, r[2], 0.02 * r[2]) << r[0] << " kg " << r[1] << " m";
  }
}

TEST(LevelTableSpec43, EachLevelAddsSixMillimetresSixSpindleTurnsAndExactCounts) {
  const Spec43Params p;
  const LevelTable t = calcLevelTableSpec43(p, wearer(1.75, 85), degToRad(10.0));
  const double rk = p.force_arm_m * p.spring_stiffness_N_per_m;  // N m per m of extension
  for (std::size_t k = 2; k <= 3; ++k) {
    const Level& lo = t.levels[k - 1];
    const Level& hi = t.levels[k];
    EXPECT_EQ(hi.level, static_cast<int>(k));
    EXPECT_NEAR(hi.nut_travel_m - lo.nut_travel_m, 0.006, 1e-15);
    EXPECT_NEAR(hi.spindle_angle_rad - lo.spindle_angle_rad, 6.0 * 2.0 * kPi, 1e-9);
    EXPECT_EQ(hi.motor_target_counts - lo.motor_target_counts, 6 * 333 * 1024);  // 2 045 952
    EXPECT_NEAR(hi.peak_torque_Nm - lo.peak_torque_Nm, rk * 0.006, 1e-12);       // F = K dx, tau = r F
  }
  EXPECT_EQ(t.levels[1].name, "low");
  EXPECT_EQ(t.levels[3].name, "high");
}

TEST(LevelTableSpec43, SpringForceTimesForceArmIsTheTorqueAndTheNutSitsWhereTheFormulaSays) {
  // F_s = K (x_n + l_0 + l_p) = tau / r (SPEC 4.3). At beta = -30 deg the pulley travel d = 0,
  // so l_p = sqrt((2R)^2 - (2R)^2) = 0 and x_1 = tau / (r K) - l_0.
  const Spec43Params p;
  const Wearer w = wearer(1.70, 68);
  const LevelTable t = calcLevelTableSpec43(p, w, degToRad(-30.0));
  const double tau = calcTargetTorque(w);
  EXPECT_NEAR(t.levels[1].nut_travel_m, tau / (p.force_arm_m * p.spring_stiffness_N_per_m) - p.wire_preload_m, 1e-12);
  for (std::size_t k = 1; k <= 3; ++k) {
    const Level& l = t.levels[k];
    EXPECT_NEAR(p.spring_stiffness_N_per_m * l.spring_extension_m * p.force_arm_m, l.peak_torque_Nm, 1e-9);
    EXPECT_NEAR(l.spindle_angle_rad, 2.0 * kPi * l.nut_travel_m / p.drive.screw_pitch_m, 1e-9);  // corrected units
  }
  // beta = 0: d = r_2 tan 30, l_p = sqrt((d + 2R)^2 - (2R)^2).
  const LevelTable t0 = calcLevelTableSpec43(p, w, 0.0);
  const double d = 0.040 * std::tan(degToRad(30.0));
  const double lp = std::sqrt((d + 0.014) * (d + 0.014) - 0.014 * 0.014);
  EXPECT_NEAR(t.levels[1].nut_travel_m - t0.levels[1].nut_travel_m, lp, 1e-12);
}

TEST(LevelTableSpec43, FreeModeLeavesTheWireSlack) {
  const Spec43Params p;
  const LevelTable t = calcLevelTableSpec43(p, wearer(1.8, 80), degToRad(20.0));
  const Level& f = t.levels[0];
  EXPECT_EQ(f.level, 0);
  EXPECT_EQ(f.name, "free");
  EXPECT_EQ(f.peak_torque_Nm, 0.0);
  EXPECT_DOUBLE_EQ(f.spring_extension_m, -p.wire_slack_m);
  EXPECT_LT(f.nut_travel_m, t.levels[1].nut_travel_m);
  // Nut at free mode is exactly slack + full extension below the low level.
  EXPECT_NEAR(t.levels[1].nut_travel_m - f.nut_travel_m, t.levels[1].spring_extension_m + p.wire_slack_m, 1e-12);
}

TEST(LevelTableSpec43, PataFollowsBetaAndBetaOutsideTheRailIsRefused) {
  const Spec43Params p;
  // SPEC 4.2: beta -30 .. +30 deg moves the PATA from about 150 to about 90 deg.
  EXPECT_NEAR(radToDeg(calcPataForBetaSpec43(p, degToRad(-30.0))), 150.0, 1e-9);
  EXPECT_NEAR(radToDeg(calcPataForBetaSpec43(p, degToRad(30.0))), 90.0, 1e-9);
  EXPECT_NEAR(calcBetaForPataSpec43(p, calcPataForBetaSpec43(p, 0.3)), 0.3, 1e-15);
  const Wearer w = wearer(1.75, 70);
  EXPECT_EQ(calcLevelTableSpec43(p, w, degToRad(12.0)).pata_rad, calcPataForBetaSpec43(p, degToRad(12.0)));
  EXPECT_THROW(calcLevelTableSpec43(p, w, degToRad(31.0)), InputError);
  EXPECT_THROW(calcLevelTableSpec43(p, w, std::nan("")), InputError);
  EXPECT_THROW(calcLevelTableSpec43(p, -1.0, 0.0), InputError);
}
