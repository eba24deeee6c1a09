// The configuration's level table is core/torque's motorised model (D-CONFIG-9) and its drive
// numbers are the model's (D-CONFIG-12): checked here against the model itself, the closed-form
// relations of SPEC 4.3 and SPEC table III.

#include <gtest/gtest.h>

#include <cmath>

#include "exo/anthropometry/arm_load.hpp"
#include "exo/common/check.hpp"
#include "exo/config/motorised_levels.hpp"
#include "exo/torque/motorised.hpp"
#include "fixtures.hpp"

using namespace exo;
using namespace exo::config;
using namespace exo::project;
namespace mp = exo::torque::motorised_param;

namespace {
Wearer wearer(double h, double m) {
  WearerSpec s;
  s.height_m = h;
  s.mass_kg = m;
  return makeWearer(s);
}
const torque::ParamValues& preset() {
  return fixture::motorisedPreset().params;
}
}  // namespace

TEST(Drive, TheFilesDriveIsTheTorqueModelsDriveInQuadratureCounts) {
  const Drive d;  // GP 22 S 333:1, 1 mm pitch, 1024-line encoder x 4 edges (D-CONFIG-12)
  EXPECT_EQ(d.counts_per_turn, 4096);
  EXPECT_EQ(d.screw_pitch_m, torque::kSpindlePitch_m);
  EXPECT_EQ(d.gear_ratio, torque::kGearRatio);
  EXPECT_EQ(countsPerSpindleTurn(d), 333 * 4096);
  // One spindle turn (1 mm of nut travel) in the torque model's counts and in the file's.
  EXPECT_EQ(countsPerSpindleTurn(d), torque::calcEncoderCounts(torque::kSpindlePitch_m));
  EXPECT_DOUBLE_EQ(spindleAngleFromNutTravel(d, 0.006), 6.0 * 2.0 * kPi);      // +6 mm = 6 turns
  EXPECT_EQ(motorCountsFromSpindleAngle(d, 6.0 * 2.0 * kPi), 6 * 333 * 4096);  // 8 183 808
  EXPECT_EQ(motorCountsFromSpindleAngle(d, -2.0 * kPi), -333 * 4096);
}

TEST(MotorisedLevels, MechanismRecordComesFromThePresetAndTheModelsDriveTrain) {
  const MechanismRecord m = mechanismRecordOf(preset());
  EXPECT_EQ(m.spring_stiffness_N_per_m, preset()[mp::kK]);  // 12 N/mm (seed 002)
  EXPECT_EQ(m.wire_preload_m, preset()[mp::kL0]);           // 5 mm
  EXPECT_EQ(m.level_step_m, torque::kLevelStep_m);
  EXPECT_EQ(m.drive, Drive{});
  torque::ParamValues stiffer = preset();
  stiffer[mp::kK] = 15000.0;
  EXPECT_EQ(mechanismRecordOf(stiffer).spring_stiffness_N_per_m, 15000.0);
  EXPECT_THROW(mechanismRecordOf({1.0, 2.0}), InputError);
  // The spring's safe extension is the model's spring travel (100 mm), not a second constant.
  EXPECT_EQ(semiActiveLimitsOf(preset()).max_spring_extension_m, preset()[mp::kTravel]);
  torque::ParamValues shorter = preset();
  shorter[mp::kTravel] = 0.06;
  EXPECT_EQ(semiActiveLimitsOf(shorter).max_spring_extension_m, 0.06);
}

TEST(MotorisedLevels, LowLevelIsTheModelsPeakAndHalfTheArmLoadAt90DegForTableIIIWearers) {
  // SPEC table III: tau_d = 0.5 tau_load(90 deg), the published values within 2 % (our wearer
  // model against theirs). The model's level-1 peak meets tau_d within 0.1 %: eq. 9 fixes the
  // force at the low level's own PATA (D-TORQUE-B-5), so only the 0.1 deg grid of the peak
  // search separates them.
  const double rows[][3] = {
      {85, 1.75, 6.30}, {66, 1.88, 5.26}, {65, 1.65, 4.55}, {68, 1.70, 4.90}, {77, 1.75, 5.71}};
  for (const auto& r : rows) {
    const Wearer w = wearer(r[1], r[0]);
    for (double beta_deg : {-20.0, 0.0, 20.0}) {
      const double beta = degToRad(beta_deg);
      const DeviceLevelTable t = calcMotorisedLevelTable(w, beta, preset());
      const torque::MotorisedLevels m =
          torque::calcLevelTable(w, beta, motorisedSetFor(w, beta, preset()));
      ASSERT_EQ(t.levels.size(), 4u);
      EXPECT_EQ(t.model, "motorised");
      for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(t.levels[k].peak_torque_Nm, m.levels[k].peak_torque_Nm);
        EXPECT_EQ(t.levels[k].nut_travel_m, m.levels[k].nut_travel_m);
        EXPECT_EQ(t.levels[k].motor_target_counts, m.levels[k].encoder_counts);
      }
      const double tau_d = calcAssistTarget(w);
      EXPECT_NEAR(t.levels[1].peak_torque_Nm, tau_d, 1e-3 * tau_d)
          << r[0] << " kg " << r[1] << " m";
      EXPECT_NEAR(t.levels[1].peak_torque_Nm, r[2], 0.02 * r[2]) << r[0] << " kg " << r[1] << " m";
    }
  }
}

TEST(MotorisedLevels, EachLevelAddsSixMillimetresSixSpindleTurnsAndTheCountsAreTheNutTravel) {
  const DeviceLevelTable t = calcMotorisedLevelTable(wearer(1.75, 85), degToRad(10.0), preset());
  const double counts_per_m = 333.0 * 4096.0 / 0.001;  // nut travel / pitch x 333 x 4096
  for (std::size_t k = 0; k <= 3; ++k) {
    const Level& l = t.levels[k];
    EXPECT_EQ(l.level, static_cast<int>(k));
    EXPECT_EQ(l.motor_target_counts, std::llround(l.nut_travel_m * counts_per_m)) << "level " << k;
    EXPECT_NEAR(l.spindle_angle_rad, 2.0 * kPi * l.nut_travel_m / 0.001, 1e-9);  // corrected units
  }
  for (std::size_t k = 2; k <= 3; ++k) {
    const Level& lo = t.levels[k - 1];
    const Level& hi = t.levels[k];
    EXPECT_NEAR(hi.nut_travel_m - lo.nut_travel_m, 0.006, 1e-15);
    EXPECT_NEAR(hi.spindle_angle_rad - lo.spindle_angle_rad, 6.0 * 2.0 * kPi, 1e-9);
    // Each row is rounded to the nearest count on its own: the step is 8 183 808 +- 1.
    EXPECT_LE(std::llabs(hi.motor_target_counts - lo.motor_target_counts - 6LL * 333 * 4096), 1);
    EXPECT_GT(hi.peak_torque_Nm, lo.peak_torque_Nm);
    EXPECT_NEAR(hi.spring_extension_m - lo.spring_extension_m, 0.006, 1e-15);
  }
  EXPECT_EQ(t.levels[1].name, "low");
  EXPECT_EQ(t.levels[2].name, "medium");
  EXPECT_EQ(t.levels[3].name, "high");
}

TEST(MotorisedLevels, SpringExtensionIsNutTravelPlusPreloadPlusInnerTangentOfSpec43) {
  // SPEC 4.3: dL = x_n + l_0 + l_p, l_p = sqrt(d_c^2 - (2R)^2), d_c = d + 2R,
  // d = r_2 (tan 30 deg + tan beta), computed here from the closed form, not from the model.
  const torque::ParamValues& p = preset();
  const Wearer w = wearer(1.70, 68);
  for (double beta_deg : {-30.0, 0.0, 25.0}) {
    const double beta = degToRad(beta_deg);
    const DeviceLevelTable t = calcMotorisedLevelTable(w, beta, p);
    const double d = p[mp::kR2] * (std::tan(degToRad(30.0)) + std::tan(beta));
    const double two_r = 2.0 * p[mp::kRadius];
    const double lp = std::sqrt((d + two_r) * (d + two_r) - two_r * two_r);
    for (const Level& l : t.levels)
      EXPECT_NEAR(l.spring_extension_m, l.nut_travel_m + p[mp::kL0] + lp, 1e-12)
          << beta_deg << " deg";
  }
}

TEST(MotorisedLevels, FreeModeLeavesTheWireSlackAtEveryAngle) {
  const Wearer w = wearer(1.8, 80);
  const double beta = degToRad(20.0);
  const DeviceLevelTable t = calcMotorisedLevelTable(w, beta, preset());
  const Level& f = t.levels[0];
  EXPECT_EQ(f.level, 0);
  EXPECT_EQ(f.name, "free");
  EXPECT_EQ(f.peak_torque_Nm, 0.0);
  EXPECT_LT(f.spring_extension_m, 0.0);
  EXPECT_LT(f.nut_travel_m, t.levels[1].nut_travel_m);
  // Along the arm's motion the extension is dL(theta) = L(theta) - L(theta_r) + (stored
  // extension at theta_r) (motorised.cpp). At the free-mode nut it never exceeds 0 on [0, 180]
  // deg and touches 0 where the rope is longest (the slack limit). 0.5 deg grid here against the
  // model's 0.25 deg: the rope length is smooth, so the grids' maxima differ by far less than 1 um.
  const torque::ParamValues p = motorisedSetFor(w, beta, preset());
  const torque::MotorisedLevels m = torque::calcLevelTable(w, beta, p);
  const torque::RopeSolver rope(torque::motorisedGeometryOf(p));
  const double l_ref = rope.at(m.force_arm_angle_rad).length_m;
  double worst = -1.0;
  for (int i = 0; i <= 360; ++i)
    worst = std::max(worst, rope.at(degToRad(0.5 * i)).length_m - l_ref + f.spring_extension_m);
  EXPECT_LE(worst, 1e-9);
  EXPECT_GT(worst, -1e-6);
}

TEST(MotorisedLevels, PataIsTheModelsAndBetaForATaskAngleIsSolvedOnTheModel) {
  const Wearer w = wearer(1.75, 85);
  const torque::MotorisedMechanism mech;
  for (double task_deg : {100.0, 120.0, 140.0}) {
    const torque::BetaSolution s = calcBetaForTask(w, degToRad(task_deg), preset());
    const DeviceLevelTable t = calcMotorisedLevelTable(w, s.beta_rad, preset());
    EXPECT_EQ(t.beta_rad, s.beta_rad);
    // solveBetaForPata bisects beta to 1e-4 deg; the PATA reached is within 0.01 deg of the task.
    EXPECT_NEAR(radToDeg(t.pata_rad), task_deg, 0.01);
    EXPECT_EQ(t.pata_rad, torque::calcPata(mech, motorisedSetFor(w, s.beta_rad, preset())));
  }
  // The PATA falls as beta rises (seed 001 Fig. 8).
  EXPECT_GT(calcMotorisedLevelTable(w, degToRad(-10.0), preset()).pata_rad,
            calcMotorisedLevelTable(w, degToRad(10.0), preset()).pata_rad);
  EXPECT_THROW(calcBetaForTask(w, degToRad(175.0), preset()), InputError);
  try {
    calcBetaForTask(w, degToRad(60.0), preset());
    ADD_FAILURE() << "60 deg is below the reachable PATA";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be reached"), std::string::npos) << e.what();
  }
  EXPECT_THROW(calcMotorisedLevelTable(w, degToRad(31.0), preset()), InputError);
  EXPECT_THROW(calcMotorisedLevelTable(w, std::nan(""), preset()), InputError);
  EXPECT_THROW(calcMotorisedLevelTable(w, 0.0, {1.0, 2.0}), InputError);
}
